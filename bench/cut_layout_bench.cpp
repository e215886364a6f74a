// Cut graph, layout and holonomy on cube surfaces of 20k, 200k and 2M faces: exactly flat (the
// cube's own lengths) and nearly flat (lengths perturbed by 1e-10 relative, as after a Ricci flow
// converged to that residual, so the layout's least-squares balancing runs).
#include <benchmark/benchmark.h>

#include <random>

#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace {

struct Cube {
  rq::Mesh mesh;
  rq::EdgeData<double> lengths;
  std::vector<int> corners;
};

Cube cube(int n, double perturbation) {
  const rq::TriangleArrays a = rq::cube_surface(n, false);
  Cube c{rq::Mesh(static_cast<int>(a.V.rows()), a.F), {}, {}};
  c.lengths = rq::edge_lengths(c.mesh, a.V);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> noise(-perturbation, perturbation);
  for (double& l : c.lengths.raw()) l *= 1 + noise(rng);
  for (int v = 0; v < a.V.rows(); ++v)
    if (a.V.row(v).cwiseAbs().minCoeff() == 1.0) c.corners.push_back(v);
  return c;
}

void cut_layout_holonomy(benchmark::State& state) {
  const Cube c = cube(static_cast<int>(state.range(0)), state.range(1) ? 1e-10 : 0.0);
  const rq::VertexData<char> singular = rq::singular_vertices(c.mesh, c.lengths);
  for (auto _ : state) {
    const rq::CutGraph cut = rq::cut_graph(c.mesh, c.lengths, c.corners);
    const rq::Layout l = rq::layout(c.mesh, c.lengths, cut, singular);
    const rq::Holonomy h = rq::holonomy(c.mesh, cut, l, singular);
    benchmark::DoNotOptimize(h.max_rotation_error);
  }
  state.counters["faces"] = c.mesh.nFaces();
}

}  // namespace

BENCHMARK(cut_layout_holonomy)
    ->ArgsProduct({{41, 129, 409}, {0, 1}})
    ->ArgNames({"n", "nearly_flat"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_MAIN();
