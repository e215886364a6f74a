// The convex discrete-conformal energy and Milnor's Lobachevsky function.
#include "ricciquad/conformal/conformal_energy.h"

#include <array>
#include <cmath>

#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

namespace {

constexpr int clausen_terms = 26;   // (1/4)^26 < 1e-15: enough for |x| ≤ π

/// ζ(2n)/(n(2n+1)) for n = 1..clausen_terms: the coefficients of the Clausen series.
std::array<double, clausen_terms + 1> clausen_coefficients() {
  std::array<double, clausen_terms + 1> c{};
  for (int n = 1; n <= clausen_terms; ++n) {
    double zeta;
    if (n == 1) zeta = M_PI * M_PI / 6;
    else if (n == 2) zeta = std::pow(M_PI, 4) / 90;
    else if (n == 3) zeta = std::pow(M_PI, 6) / 945;
    else {
      zeta = 0;   // Σ k^(−2n) with n ≥ 4: the terms past k = 60 are below 1e-25
      for (int k = 60; k >= 1; --k) zeta += std::pow(static_cast<double>(k), -2.0 * n);
    }
    c[n] = zeta / (n * (2.0 * n + 1));
  }
  return c;
}

/// Clausen's Cl₂(x) = x − x·log|x| + Σ_n ζ(2n)/(n(2n+1))·x·(x/2π)^(2n) for |x| ≤ π
/// (from the Bernoulli series of Abramowitz–Stegun 27.8), extended by 2π-periodicity.
double clausen2(double x) {
  static const std::array<double, clausen_terms + 1> coefficient = clausen_coefficients();
  x = std::remainder(x, 2 * M_PI);   // now in [−π, π]
  if (x == 0) return 0;
  const double q = (x / (2 * M_PI)) * (x / (2 * M_PI));
  double series = 0;
  for (int n = clausen_terms; n >= 1; --n) series = (series + coefficient[n]) * q;
  return x - x * std::log(std::abs(x)) + x * series;
}

}  // namespace

double lobachevsky(double theta) { return 0.5 * clausen2(2 * theta); }

double conformal_energy(const Mesh& mesh, const EdgeData<double>& lengths, const CornerData<double>& angles,
                        const VertexData<double>& target_angles, const Eigen::VectorXd& u) {
  double energy = 0;
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const double alpha = angles[c];
    energy += 2 * alpha * std::log(lengths[opposite_edge(mesh, Corner{c})]) + 2 * lobachevsky(alpha) -
              M_PI * u[mesh.vertex(Corner{c}).idx];
  }
  for (int v = 0; v < mesh.nVertices(); ++v) energy += target_angles[v] * u[v];
  return energy;
}

double flip_invariant_offset(const Mesh& mesh, const EdgeData<double>& base_lengths) {
  double sum = 0;
  for (int e = 0; e < mesh.nEdges(); ++e) sum += std::log(base_lengths[e]);
  return -2 * M_PI * sum;
}

}  // namespace rq
