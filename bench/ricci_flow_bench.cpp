// Ricci flow benchmark (the Ricci flow's speed goals): time, Newton iterations and peak memory on generated
// meshes of about 10k, 100k and 1M vertices, against one factorization of the same Hessian.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "ricciquad/conformal/cotan_laplacian.h"
#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/conformal/sparse_cholesky.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace {

/// A benchmark case: mesh, initial lengths, targets.
struct FlowCase {
  std::unique_ptr<rq::Mesh> mesh;
  rq::EdgeData<double> lengths;
  rq::VertexData<double> targets;
};

/// Sphere-like cube with n×n squares per side and its 8 corners as cones of valence 3
/// (kind 0), or a torus of n×n/4 squares without cones (kind 1).
const FlowCase& flow_case(int kind, int n) {
  static std::map<std::pair<int, int>, FlowCase> cache;
  FlowCase& c = cache[{kind, n}];
  if (c.mesh) return c;
  const rq::TriangleArrays g = kind == 0 ? rq::cube_surface(n, true) : rq::torus(n, n / 4, 2.0, 0.7);
  c.mesh = std::make_unique<rq::Mesh>(static_cast<int>(g.V.rows()), g.F);
  c.lengths = rq::edge_lengths(*c.mesh, g.V);
  c.targets = rq::VertexData<double>(static_cast<std::size_t>(g.V.rows()), 2 * M_PI);
  if (kind == 0)
    for (int s = 0; s < 8; ++s) {
      const Eigen::RowVector3d corner((s & 1) ? 1 : -1, (s & 2) ? 1 : -1, (s & 4) ? 1 : -1);
      Eigen::Index best;
      (g.V.rowwise() - corner.normalized()).rowwise().squaredNorm().minCoeff(&best);
      c.targets[static_cast<int>(best)] = 3 * M_PI / 2;
    }
  return c;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;   // ru_maxrss is in KiB on Linux
}

void set_common_counters(benchmark::State& state, const FlowCase& c) {
  state.counters["vertices"] = c.mesh->nVertices();
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

/// The whole flow to max angle error 1e-10.
void BM_RicciFlow(benchmark::State& state) {
  const FlowCase& c = flow_case(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  rq::RicciFlowOptions options;
  options.solver = static_cast<rq::LinearSolver>(state.range(2));
  rq::ConeMetric m;
  for (auto _ : state) m = rq::ricci_flow(*c.mesh, c.lengths, c.targets, options);
  state.counters["newton_iterations"] = m.iterations;
  state.counters["factorizations"] = m.factorizations;
  state.counters["max_angle_error"] = m.max_angle_error;
  state.counters["gauss_bonnet_defect"] = m.gauss_bonnet_defect;
  set_common_counters(state, c);
}

/// Baseline: one numeric factorization of the cotan Laplacian of the same mesh (symbolic excluded).
void BM_Factorization(benchmark::State& state) {
  const FlowCase& c = flow_case(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const rq::LaplacianPattern pattern = rq::laplacian_pattern(*c.mesh, {0});
  std::vector<double> values;
  rq::assemble_cotan_laplacian(*c.mesh, pattern, rq::corner_cotans(*c.mesh, c.lengths), values);
  rq::SparseCholesky solver(pattern, static_cast<rq::LinearSolver>(state.range(2)));
  for (auto _ : state) solver.factorize(values);
  set_common_counters(state, c);
}

// Arguments: kind (0 cube with 8 cones, 1 torus), n, solver (1 CHOLMOD, 2 SimplicialLDLT).
void sizes(benchmark::internal::Benchmark* b) {
  for (int solver : {1, 2}) {
    b->Args({0, 41, solver})->Args({1, 200, solver});     // ≈10k vertices
    b->Args({0, 129, solver})->Args({1, 632, solver});    // ≈100k
    b->Args({0, 408, solver})->Args({1, 2000, solver});   // ≈1M
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_RicciFlow)->Apply(sizes);
BENCHMARK(BM_Factorization)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
