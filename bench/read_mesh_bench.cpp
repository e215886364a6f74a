// Reader/writer speed on a 1M-vertex grid, 17-digit and 6-digit text (goal: a 1M-vertex OBJ loads in well
// under a second).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "ricciquad/io/read_mesh.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/mesh/generators.h"

namespace {

/// A 999×999-square grid (1,000,000 vertices, 1,996,002 triangles), written once per extension.
const std::string& grid_file(const std::string& extension) {
  static std::string paths[3];
  const int slot = extension == ".obj" ? 0 : extension == ".off" ? 1 : 2;
  if (paths[slot].empty()) {
    const rq::TriangleArrays grid = rq::grid_rectangle(999, 999, 1.0, 1.0);
    paths[slot] = (std::filesystem::temp_directory_path() / ("rq-bench-grid" + extension)).string();
    rq::write_mesh(paths[slot], grid.V, grid.F);
  }
  return paths[slot];
}

/// The same grid as a typical exported OBJ: six decimals per coordinate ("v 0.123123 0.456456 0.000000").
const std::string& six_digit_obj() {
  static std::string path;
  if (path.empty()) {
    const rq::TriangleArrays grid = rq::grid_rectangle(999, 999, 1.0, 1.0);
    path = (std::filesystem::temp_directory_path() / "rq-bench-grid6.obj").string();
    std::FILE* out = std::fopen(path.c_str(), "w");
    for (Eigen::Index v = 0; v < grid.V.rows(); ++v)
      std::fprintf(out, "v %.6f %.6f %.6f\n", grid.V(v, 0), grid.V(v, 1), grid.V(v, 2));
    for (Eigen::Index f = 0; f < grid.F.rows(); ++f)
      std::fprintf(out, "f %d %d %d\n", grid.F(f, 0) + 1, grid.F(f, 1) + 1, grid.F(f, 2) + 1);
    std::fclose(out);
  }
  return path;
}

void read_file(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    const rq::PolygonSoup soup = rq::read_mesh(path);
    benchmark::DoNotOptimize(soup.V.data());
  }
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}

void BM_ReadObj1M(benchmark::State& state) { read_file(state, grid_file(".obj")); }
void BM_ReadObj1MSixDigits(benchmark::State& state) { read_file(state, six_digit_obj()); }
void BM_ReadOff1M(benchmark::State& state) { read_file(state, grid_file(".off")); }
void BM_ReadPly1M(benchmark::State& state) { read_file(state, grid_file(".ply")); }

void BM_WriteObj1M(benchmark::State& state) {
  const rq::TriangleArrays grid = rq::grid_rectangle(999, 999, 1.0, 1.0);
  const std::string path = (std::filesystem::temp_directory_path() / "rq-bench-write.obj").string();
  for (auto _ : state) rq::write_mesh(path, grid.V, grid.F);
  std::filesystem::remove(path);
}

BENCHMARK(BM_ReadObj1M)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ReadObj1MSixDigits)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ReadOff1M)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ReadPly1M)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WriteObj1M)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
