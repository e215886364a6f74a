// Seed corpora of the fuzz drivers (tests/fuzz/corpus/<format>/) and the inputs derived from them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mutator.h"

namespace rq::fuzz {

/// The seed files of one format, in name order.
struct Corpus {
  std::vector<std::string> names;
  std::vector<std::string> inputs;
};

/// Reads every regular file of `folder`, sorted by name; throws std::runtime_error when there is none.
Corpus read_corpus(const std::string& folder);

/// Input number `iteration` of a run with `seed`: a corpus entry mutated by `mutator`, drawn from
/// a random stream of its own, so that any iteration can be replayed alone.
std::string fuzz_input(const Corpus& corpus, const Mutator& mutator, std::uint64_t seed, std::uint64_t iteration);

}  // namespace rq::fuzz
