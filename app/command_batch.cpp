// `ricciquad batch INPUT_DIR OUT_DIR [options]`: quad meshes for a folder of inputs on Dask (docs/batch.md).
// The batch runner is the Python package's ricciquad.batch; this command hands it every argument unparsed
// and replaces itself by `PYTHON -m ricciquad.batch …` (execvp), so signals and the exit code pass through.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "ricciquad/core/error.h"

namespace rq::cli {
namespace {

/// The interpreter that has the ricciquad package: $RICCIQUAD_PYTHON, else the one fixed at configure time
/// (CMake cache variable RICCIQUAD_PYTHON_EXECUTABLE, by default the .venv that scripts/setup makes).
std::string batch_python() {
  const char* chosen = std::getenv("RICCIQUAD_PYTHON");
  return chosen != nullptr && *chosen != '\0' ? chosen : RQ_PYTHON_EXECUTABLE;
}

/// Replaces this process by `python -m ricciquad.batch args…`; throws InputError (exit 3) when it cannot.
[[noreturn]] void exec_batch(const std::string& python, const std::vector<std::string>& args) {
  std::vector<std::string> words = {python, "-m", "ricciquad.batch"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  execvp(argv[0], argv.data());
  const std::string why = std::strerror(errno);
  throw InputError("cannot run the Python interpreter " + python + " (" + why +
                   "): run scripts/setup, which installs the ricciquad package into .venv, or set RICCIQUAD_PYTHON "
                   "to a Python that has it");
}

}  // namespace

Command add_batch_command(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "batch", "Quad meshes for every mesh and domain spec in a folder, one Dask task each (a local cluster, or "
               "--scheduler tcp://HOST:PORT), each in a child process with a time limit; writes the meshes, "
               "reports, thumbnails, summary.csv and the gallery index.html, and resumes where an earlier run "
               "stopped. Runs `python -m ricciquad.batch` with the same arguments (RICCIQUAD_PYTHON chooses the "
               "interpreter): `ricciquad batch --help` lists its options.");
  app->prefix_command();   // everything after `batch`, options included, is left for ricciquad.batch
  app->allow_extras();     // nothing after it is an error of this parser
  app->set_help_flag();    // so --help reaches ricciquad.batch too
  return {app, [app]() -> int { exec_batch(batch_python(), app->remaining()); }};
}

}  // namespace rq::cli
