// Exact orient2d: a floating-point filter backed by exact expansion arithmetic (Shewchuk 1997).
#include "ricciquad/trace/robust_predicates.h"

#include <cmath>
#include <limits>
#include <vector>

namespace rq {
namespace {

/// Error-free sum: a + b == s + e exactly (Knuth's two-sum).
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

/// Error-free product: a·b == p + e exactly (fused multiply-add).
void two_product(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

/// Adds b to a nonoverlapping expansion (components in increasing magnitude), keeping it
/// nonoverlapping and dropping zero components (Shewchuk's GROW-EXPANSION with zero elimination).
void grow_expansion(std::vector<double>& expansion, double b) {
  std::vector<double> grown;
  grown.reserve(expansion.size() + 1);
  double q = b;
  for (double component : expansion) {
    double sum, err;
    two_sum(q, component, sum, err);
    if (err != 0) grown.push_back(err);
    q = sum;
  }
  if (q != 0) grown.push_back(q);
  expansion.swap(grown);
}

/// Exact sign of the determinant, expanded into the six products of input coordinates.
int exact_orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  // det = bx·cy − bx·ay − ax·cy − by·cx + by·ax + ay·cx (the ax·ay terms cancel).
  const double terms[6][3] = {{b.x(), c.y(), 1}, {b.x(), a.y(), -1}, {a.x(), c.y(), -1},
                              {b.y(), c.x(), -1}, {b.y(), a.x(), 1}, {a.y(), c.x(), 1}};
  std::vector<double> expansion;
  for (const auto& t : terms) {
    double p, e;
    two_product(t[0] * t[2], t[1], p, e);   // negation is exact
    grow_expansion(expansion, e);
    grow_expansion(expansion, p);
  }
  if (expansion.empty()) return 0;
  return expansion.back() > 0 ? 1 : -1;   // the largest component decides the sign
}

}  // namespace

int orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  constexpr double eps = std::numeric_limits<double>::epsilon() / 2;
  const double bound = (3.0 + 16.0 * eps) * eps * (std::fabs(left) + std::fabs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return exact_orient2d(a, b, c);
}

}  // namespace rq
