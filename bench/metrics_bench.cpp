// Quad-mesh metrics throughput (goal: the Hausdorff distance of 100k × 100k faces well under 1 s).
#include <benchmark/benchmark.h>

#include "ricciquad/mesh/generators.h"
#include "ricciquad/metrics/hausdorff.h"
#include "ricciquad/metrics/quad_generators.h"
#include "ricciquad/metrics/quad_quality.h"
#include "ricciquad/metrics/quad_topology.h"

namespace {

// Two tori of about 100k faces each: a triangle mesh (the input) and a coarser-sampled quad mesh.
void BM_HausdorffTorus100k(benchmark::State& state) {
  const rq::TriangleArrays input = rq::torus(316, 158, 2.0, 0.5);   // 99,856 triangles
  const rq::QuadArrays quads = rq::quad_torus(447, 224, 2.0, 0.5);   // 100,128 quads
  for (auto _ : state) benchmark::DoNotOptimize(rq::hausdorff_distance(quads.V, quads.Q, input.V, input.F));
  state.counters["faces_a"] = static_cast<double>(quads.Q.rows());
  state.counters["faces_b"] = static_cast<double>(input.F.rows());
}
BENCHMARK(BM_HausdorffTorus100k)->Unit(benchmark::kMillisecond);

// Two triangle tori of about 100k faces each, sampled differently.
void BM_HausdorffTriangles100k(benchmark::State& state) {
  const rq::TriangleArrays input = rq::torus(316, 158, 2.0, 0.5);   // 99,856 triangles
  const rq::TriangleArrays other = rq::torus(300, 166, 2.0, 0.5);   // 99,600 triangles
  for (auto _ : state) benchmark::DoNotOptimize(rq::hausdorff_distance(other.V, other.F, input.V, input.F));
}
BENCHMARK(BM_HausdorffTriangles100k)->Unit(benchmark::kMillisecond);

void BM_QuadQuality100k(benchmark::State& state) {
  const rq::QuadArrays quads = rq::quad_torus(447, 224, 2.0, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(rq::quad_quality(quads.V, quads.Q));
}
BENCHMARK(BM_QuadQuality100k)->Unit(benchmark::kMillisecond);

void BM_QuadTopology100k(benchmark::State& state) {
  const rq::QuadArrays quads = rq::quad_torus(447, 224, 2.0, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(rq::quad_topology(quads.V, quads.Q));
}
BENCHMARK(BM_QuadTopology100k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
