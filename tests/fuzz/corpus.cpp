// Loading a seed corpus and deriving the mutated input of one iteration.
#include "corpus.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rq::fuzz {

Corpus read_corpus(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file()) files.push_back(entry.path());
  if (files.empty()) throw std::runtime_error("no seed files in " + folder);
  std::sort(files.begin(), files.end());
  Corpus corpus;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    corpus.names.push_back(file.filename().string());
    corpus.inputs.push_back(bytes.str());
  }
  return corpus;
}

std::string fuzz_input(const Corpus& corpus, const Mutator& mutator, std::uint64_t seed, std::uint64_t iteration) {
  Random random(seed * 0x9e3779b97f4a7c15ULL + iteration);
  random.next();   // decorrelate neighbouring iterations
  const std::string& input = corpus.inputs[random.below(corpus.inputs.size())];
  const std::string& other = corpus.inputs[random.below(corpus.inputs.size())];
  return mutator.mutate(input, other, random);
}

}  // namespace rq::fuzz
