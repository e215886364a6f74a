// Shared helpers for the GoogleTest suites: data paths, temp folders, running the CLI.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq::test {

/// Path of a mesh in ../shared/data/meshes.
std::string shared_mesh(const std::string& name);
/// Every mesh file name listed in ../shared/data/meshes/MANIFEST.tsv.
std::vector<std::string> shared_mesh_names();
/// Path of a file in examples/.
std::string example(const std::string& name);
/// A fresh empty folder under the system temp dir, unique per call.
std::string temp_dir();
/// Writes `text` to `path`.
void write_text(const std::string& path, const std::string& text);
/// Reads a whole file.
std::string read_text(const std::string& path);

/// Result of running the ricciquad CLI.
struct CliResult {
  int exit_code = -1;
  std::string out, err;
};
/// Runs build/ricciquad with `args` (shell-quoted here), capturing stdout and stderr.
CliResult run_cli(const std::vector<std::string>& args);

/// The first line of a message, cut to `width` characters (with "…" when cut): a table cell.
std::string first_line(const std::string& message, std::size_t width);

/// Triangle arrays as the pipeline's input, as if read from a file with every vertex kept.
LoadedInput input_of(const TriangleArrays& mesh);

/// k indices of `pool` far apart: farthest-point sampling by Euclidean distance between rows of
/// V, starting at pool.front() (cone placement for property tests).
std::vector<int> farthest_point_sample(const Eigen::MatrixXd& V, const std::vector<int>& pool, int k);

/// The message of the InputError that `action` throws, or "" when it throws none.
template <class Action>
std::string input_error_message(Action&& action) {
  try {
    action();
  } catch (const rq::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace rq::test
