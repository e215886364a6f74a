// Shared helpers for the GoogleTest suites.
#include "test_support.h"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace rq::test {

std::string shared_mesh(const std::string& name) { return std::string(RQ_SHARED_MESHES) + "/" + name; }

std::vector<std::string> shared_mesh_names() {
  std::ifstream in(shared_mesh("MANIFEST.tsv"));
  std::vector<std::string> names;
  std::string line;
  std::getline(in, line);   // header
  while (std::getline(in, line))
    if (!line.empty()) names.push_back(line.substr(0, line.find('\t')));
  return names;
}

std::string example(const std::string& name) { return std::string(RQ_EXAMPLES_DIR) + "/" + name; }

std::string temp_dir() {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rq-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

CliResult run_cli(const std::vector<std::string>& args) {
  const std::string dir = temp_dir();
  std::string cmd = quote(RQ_CLI);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " >" + quote(dir + "/out") + " 2>" + quote(dir + "/err") + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(dir + "/out");
  r.err = read_text(dir + "/err");
  std::filesystem::remove_all(dir);
  return r;
}

std::string first_line(const std::string& message, std::size_t width) {
  std::string line = message.substr(0, message.find('\n'));
  return line.size() > width ? line.substr(0, width) + "…" : line;
}

LoadedInput input_of(const TriangleArrays& mesh) {
  LoadedInput input;
  input.V = mesh.V;
  input.F = mesh.F;
  input.file_vertices = static_cast<int>(mesh.V.rows());
  for (int v = 0; v < mesh.V.rows(); ++v) input.input_vertex.push_back(v);
  return input;
}

std::vector<int> farthest_point_sample(const Eigen::MatrixXd& V, const std::vector<int>& pool, int k) {
  std::vector<int> chosen{pool.front()};
  std::vector<double> distance(pool.size(), std::numeric_limits<double>::infinity());
  while (static_cast<int>(chosen.size()) < k) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      distance[i] = std::min(distance[i], (V.row(pool[i]) - V.row(chosen.back())).norm());
      if (distance[i] > distance[best]) best = i;
    }
    chosen.push_back(pool[best]);
  }
  return chosen;
}

}  // namespace rq::test
