// rq_fuzz_cli: the end-to-end fuzz check of the ricciquad binary on mutated files.
//
//   rq_fuzz_cli RICCIQUAD CORPUS_ROOT [--runs N] [--seed S] [--timeout SECONDS] [--failures DIR]
//
// Run I mutates a seed of one mesh format (cycling through obj, off, ply-ascii, ply-binary,
// stl-ascii, stl-binary) or a cone spec, and runs `ricciquad info FILE`, `ricciquad refine FILE -o
// out.obj` or, for a cone spec, `ricciquad flatten grid.obj --cones FILE -o out.obj` on a 4×4 grid.
// Every run must exit 0, 2, 3 or 4 within the time limit, never end by a signal or print
// "internal error", and leave its folder holding the input and, only after exit 0, the output,
// which must read back as a valid mesh.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../src/viewer/html_chromium.h"
#include "corpus.h"
#include "formats.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/validate.h"

namespace {

namespace fs = std::filesystem;
using namespace rq::fuzz;

struct Options {
  std::string cli, corpus;
  std::uint64_t runs = 200, seed = 1;
  double timeout = 60;
  std::string failures = "fuzz-failures";
};

Options parse_options(int argc, char** argv) {
  if (argc < 3)
    throw std::invalid_argument("usage: rq_fuzz_cli RICCIQUAD CORPUS_ROOT [--runs N] [--seed S] [--timeout SECONDS] "
                                "[--failures DIR]");
  Options o;
  o.cli = argv[1];
  o.corpus = argv[2];
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--runs") o.runs = std::stoull(value);
    else if (flag == "--seed") o.seed = std::stoull(value);
    else if (flag == "--timeout") o.timeout = std::stod(value);
    else if (flag == "--failures") o.failures = value;
    else throw std::invalid_argument("unknown option " + flag);
  }
  return o;
}

/// What one run did wrong, or "" when it behaved.
std::string misbehaviour(const rq::ProcessOutcome& outcome, const fs::path& folder, const std::string& input_name,
                         bool writes_output) {
  if (outcome.timed_out) return "hung (over the time limit)";
  const int code = outcome.exit_code;
  if (code != 0 && code != 2 && code != 3 && code != 4)
    return "exit status " + std::to_string(code) + (code > 128 ? " (a signal)" : "") + ": " + outcome.stderr_tail;
  if (outcome.stderr_tail.find("internal error") != std::string::npos) return "internal error: " + outcome.stderr_tail;
  std::set<std::string> expected = {input_name};
  if (writes_output && code == 0) expected.insert("out.obj");
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(folder)) found.insert(entry.path().filename().string());
  if (found != expected) {
    std::string names;
    for (const std::string& name : found) names += " " + name;
    return "exit " + std::to_string(code) + " left the folder holding" + names;
  }
  if (!writes_output || code != 0) return "";
  try {
    rq::require_valid(rq::read_mesh((folder / "out.obj").string()));
  } catch (const std::exception& e) {
    return std::string("the output does not read back as a valid mesh: ") + e.what();
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    const std::vector<std::string> names = {"obj", "off", "ply-ascii", "ply-binary", "stl-ascii", "stl-binary", "cones"};
    std::vector<Corpus> corpora;
    std::vector<Mutator> mutators;
    for (const std::string& name : names) {
      corpora.push_back(read_corpus(o.corpus + "/" + name));
      mutators.emplace_back(fuzz_format(name).dictionary);
    }
    const fs::path scratch = fs::temp_directory_path() / ("rq-fuzz-cli-" + std::to_string(::getpid()));
    const fs::path folder = scratch / "run", grid = scratch / "grid.obj", stderr_path = scratch / "stderr";
    fs::create_directories(folder);
    fs::create_directories(o.failures);
    const rq::TriangleArrays grid_mesh = rq::grid_rectangle(4, 4, 1, 1);
    rq::write_mesh(grid.string(), grid_mesh.V, grid_mesh.F);

    const auto start = std::chrono::steady_clock::now();
    long long failed = 0;
    std::vector<long long> exit_counts(5, 0);
    for (std::uint64_t i = 0; i < o.runs; ++i) {
      const std::size_t k = i % names.size();
      const FuzzFormat& format = fuzz_format(names[k]);
      const std::string input = fuzz_input(corpora[k], mutators[k], o.seed, i);
      const std::string input_name = "input" + format.extension, input_path = (folder / input_name).string();
      std::FILE* file = std::fopen(input_path.c_str(), "wb");
      if (!file) throw std::runtime_error("cannot write " + input_path);
      std::fwrite(input.data(), 1, input.size(), file);
      std::fclose(file);
      const std::string out = (folder / "out.obj").string();
      std::vector<std::string> command = {o.cli};
      bool writes_output = true;
      if (names[k] == "cones") {
        command.insert(command.end(), {"flatten", grid.string(), "--cones", input_path, "-o", out, "--quiet"});
      } else if ((i / names.size()) % 2 == 0) {
        command.insert(command.end(), {"info", input_path, "--quiet"});
        writes_output = false;
      } else {
        command.insert(command.end(), {"refine", input_path, "-o", out, "--times", "1", "--quiet"});
      }
      const rq::ProcessOutcome outcome = rq::run_process(command, stderr_path.string(), o.timeout);
      if (outcome.exit_code >= 0 && outcome.exit_code < 5) ++exit_counts[static_cast<std::size_t>(outcome.exit_code)];
      const std::string problem = misbehaviour(outcome, folder, input_name, writes_output);
      if (!problem.empty()) {
        ++failed;
        const fs::path saved = fs::path(o.failures) / ("cli-" + std::to_string(o.seed) + "-" + std::to_string(i) + format.extension);
        fs::copy_file(input_path, saved, fs::copy_options::overwrite_existing);
        std::cerr << "rq_fuzz_cli: run " << i << " (" << command[1] << " on a mutated " << names[k] << ", saved as "
                  << saved.string() << "): " << problem << "\n";
      }
      for (const auto& entry : fs::directory_iterator(folder)) fs::remove_all(entry.path());
    }
    fs::remove_all(scratch);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("rq_fuzz_cli: %llu runs in %.1f s: exit 0: %lld, 2: %lld, 3: %lld, 4: %lld; %lld misbehaved\n",
                static_cast<unsigned long long>(o.runs), seconds, exit_counts[0], exit_counts[2], exit_counts[3],
                exit_counts[4], failed);
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "rq_fuzz_cli: " << e.what() << "\n";
    return 2;
  }
}
