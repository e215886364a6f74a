// Benchmark: Gmsh triangulation of the paper's rectangle with two holes (examples/rect-holes-*),
// and cone resolution with automatic corners on the result.
// Run: build/bench/triangulate_domain_bench --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <string>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/domain/domain.h"

namespace {

rq::DomainSpec rectangle_with_two_holes(int target_vertices) {
  return rq::parse_domain_spec(R"({"outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
    "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [3, 1], "radius": 0.4}}],
    "target_vertices": )" + std::to_string(target_vertices) + R"(,
    "cones": [{"position": [1.5, 0.5], "valence": 5}, {"position": [2.5, 0.5], "valence": 5},
              {"position": [1.5, 1.5], "valence": 5}, {"position": [2.5, 1.5], "valence": 5}], "corners": "none"})",
                               "bench");
}

void BM_TriangulateDomain(benchmark::State& state) {
  const rq::DomainSpec spec = rectangle_with_two_holes(static_cast<int>(state.range(0)));
  long vertices = 0;
  for (auto _ : state) {
    const rq::DomainMesh d = rq::triangulate_domain(spec);
    vertices = d.V.rows();
    benchmark::DoNotOptimize(d.F.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_TriangulateDomain)->Arg(10500)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ResolveConesWithAutoCorners(benchmark::State& state) {
  const rq::DomainMesh d = rq::triangulate_domain(rectangle_with_two_holes(static_cast<int>(state.range(0))));
  const rq::Mesh mesh(static_cast<int>(d.V.rows()), d.F);
  rq::ConeSpec spec = d.cones;
  spec.corners = rq::ConeSpec::Corners::Auto;
  for (auto _ : state) benchmark::DoNotOptimize(rq::resolve_cones(spec, mesh, d.V).cones.size());
  state.counters["vertices"] = static_cast<double>(d.V.rows());
}
BENCHMARK(BM_ResolveConesWithAutoCorners)->Arg(10500)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
