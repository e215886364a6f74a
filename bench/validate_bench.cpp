// Validation and Loop subdivision throughput on procedural meshes (goal: 1M faces well under 1 s).
#include <benchmark/benchmark.h>

#include "ricciquad/io/polygon_soup.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/loop_subdivision.h"
#include "ricciquad/mesh/validate.h"

namespace {

// A torus with 2·n_major·n_minor faces as an indexed soup, or as STL (every corner separate).
rq::PolygonSoup torus_soup(int n_major, int n_minor, bool stl) {
  const rq::TriangleArrays t = rq::torus(n_major, n_minor, 2.0, 0.5);
  rq::PolygonSoup soup;
  soup.from_stl = stl;
  soup.V = stl ? Eigen::MatrixXd(3 * t.F.rows(), 3) : t.V;
  for (int f = 0; f < t.F.rows(); ++f) {
    std::vector<int> face(3);
    for (int k = 0; k < 3; ++k) {
      face[k] = stl ? 3 * f + k : t.F(f, k);
      if (stl) soup.V.row(3 * f + k) = t.V.row(t.F(f, k));
    }
    soup.faces.push_back(face);
  }
  return soup;
}

void BM_ValidateIndexed(benchmark::State& state) {
  const rq::PolygonSoup soup = torus_soup(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)) / 2, false);
  for (auto _ : state) benchmark::DoNotOptimize(rq::validate(soup));
  state.counters["faces"] = static_cast<double>(soup.faces.size());
}
BENCHMARK(BM_ValidateIndexed)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_ValidateStl(benchmark::State& state) {
  const rq::PolygonSoup soup = torus_soup(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)) / 2, true);
  for (auto _ : state) benchmark::DoNotOptimize(rq::validate(soup));
  state.counters["faces"] = static_cast<double>(soup.faces.size());
}
BENCHMARK(BM_ValidateStl)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_LoopSubdivision(benchmark::State& state) {
  const rq::TriangleArrays t = rq::torus(250, 125, 2.0, 0.5);   // 62,500 faces
  for (auto _ : state) benchmark::DoNotOptimize(rq::loop_subdivision(t.V, t.F, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_LoopSubdivision)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
