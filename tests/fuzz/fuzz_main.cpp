// rq_fuzz: the in-process mutation fuzzer of the mesh readers and the JSON spec parsers.
//
//   rq_fuzz FORMAT CORPUS_DIR [--iterations N] [--seed S] [--only I] [--timeout SECONDS] [--failures DIR]
//           [--verbose]
//
// Runs every seed of CORPUS_DIR, then N deterministic mutations of them (input I depends only on
// S and I: --only I replays it and saves it in the failures folder), through check_input. Every input must be accepted with a
// consistent result or refused with InputError or NumericalError (the CLI's exits 3 and 4);
// anything else is saved to the failures folder and makes the exit status 1.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "corpus.h"
#include "crash_guard.h"
#include "formats.h"
#include "input_checks.h"
#include "ricciquad/core/error.h"

namespace {

using namespace rq::fuzz;

struct Options {
  std::string format, corpus;
  std::uint64_t iterations = 1000, seed = 1;
  long long only = -1;
  unsigned timeout = 10;
  std::string failures = "fuzz-failures";
  bool verbose = false;   // print the NumericalError refusals too
};

Options parse_options(int argc, char** argv) {
  if (argc < 3) throw std::invalid_argument("usage: rq_fuzz FORMAT CORPUS_DIR [--iterations N] [--seed S] [--only I] "
                                            "[--timeout SECONDS] [--failures DIR] [--verbose]");
  Options o;
  o.format = argv[1];
  o.corpus = argv[2];
  for (int i = 3; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--verbose") {
      o.verbose = true;
      --i;
      continue;
    }
    if (i + 1 == argc) throw std::invalid_argument(flag + " needs a value");
    const std::string value = argv[i + 1];
    if (flag == "--iterations") o.iterations = std::stoull(value);
    else if (flag == "--seed") o.seed = std::stoull(value);
    else if (flag == "--only") o.only = std::stoll(value);
    else if (flag == "--timeout") o.timeout = static_cast<unsigned>(std::stoul(value));
    else if (flag == "--failures") o.failures = value;
    else throw std::invalid_argument("unknown option " + flag);
  }
  return o;
}

/// Tally of one run.
struct Tally {
  long long accepted = 0, refused = 0, numerical = 0, failed = 0;
};

/// Runs one input; a failure is printed and saved under `save_path`.
void run_one(const std::string& format, const std::string& input, const std::string& label,
             const std::string& save_path, bool verbose, Tally& tally) {
  std::string failure;
  guard_input(input, save_path);
  try {
    check_input(format, input);
    ++tally.accepted;
  } catch (const rq::InputError&) {
    ++tally.refused;
  } catch (const rq::NumericalError& e) {
    ++tally.numerical;
    if (verbose) std::cerr << "rq_fuzz " << format << ": " << label << ": NumericalError: " << e.what() << "\n";
  } catch (const ContractViolation& e) {
    failure = std::string("contract violation: ") + e.what();
  } catch (const std::exception& e) {
    failure = std::string("unexpected exception (not InputError): ") + e.what();
  } catch (...) {
    failure = "an exception of unknown type";
  }
  unguard_input();
  if (failure.empty()) return;
  ++tally.failed;
  save_input(input, save_path);
  std::cerr << "rq_fuzz " << format << ": " << label << ": " << failure << "; saved as " << save_path << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    const FuzzFormat& format = fuzz_format(o.format);
    const Corpus corpus = read_corpus(o.corpus);
    const Mutator mutator(format.dictionary);
    std::filesystem::create_directories(o.failures);
    install_crash_guard(o.timeout);
    const auto start = std::chrono::steady_clock::now();
    Tally tally;
    const auto path_of = [&](const std::string& name) { return o.failures + "/" + o.format + "-" + name + format.extension; };
    if (o.only < 0)
      for (std::size_t i = 0; i < corpus.inputs.size(); ++i)
        run_one(o.format, corpus.inputs[i], "seed " + corpus.names[i], path_of("seed-" + corpus.names[i]), o.verbose, tally);
    const std::uint64_t first = o.only < 0 ? 0 : static_cast<std::uint64_t>(o.only);
    const std::uint64_t last = o.only < 0 ? o.iterations : first + 1;
    for (std::uint64_t i = first; i < last; ++i) {
      const std::string input = fuzz_input(corpus, mutator, o.seed, i);
      if (o.only >= 0) save_input(input, path_of(std::to_string(o.seed) + "-" + std::to_string(i)));   // to inspect
      run_one(o.format, input, "input " + std::to_string(i) + " (seed " + std::to_string(o.seed) + ")",
              path_of(std::to_string(o.seed) + "-" + std::to_string(i)), o.verbose, tally);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("rq_fuzz %s: %lld inputs (%zu seeds + mutations) in %.1f s: %lld accepted, %lld refused with "
                "InputError, %lld with NumericalError, %lld failed\n",
                o.format.c_str(), tally.accepted + tally.refused + tally.numerical + tally.failed,
                o.only < 0 ? corpus.inputs.size() : 0, seconds, tally.accepted, tally.refused, tally.numerical,
                tally.failed);
    return tally.failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "rq_fuzz: " << e.what() << "\n";
    return 2;
  }
}
