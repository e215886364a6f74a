// Area, boundary length and the mesh size ↔ vertex count estimate of a planar domain.
#include <cmath>

#include "ricciquad/domain/domain.h"
#include "ricciquad/domain/polygon.h"

namespace rq {

double domain_area(const DomainSpec& spec) {
  double area = std::fabs(polygon_signed_area(spec.outer));
  for (const DomainHole& h : spec.holes)
    area -= h.polygon.rows() > 0 ? std::fabs(polygon_signed_area(h.polygon)) : M_PI * h.radius * h.radius;
  return area;
}

double domain_boundary_length(const DomainSpec& spec) {
  double length = polygon_perimeter(spec.outer);
  for (const DomainHole& h : spec.holes) length += h.polygon.rows() > 0 ? polygon_perimeter(h.polygon) : 2 * M_PI * h.radius;
  return length;
}

double expected_vertices(const DomainSpec& spec, double h) {
  const double chi = 1.0 - static_cast<double>(spec.holes.size());
  return 2 * domain_area(spec) / (std::sqrt(3.0) * h * h) + domain_boundary_length(spec) / (2 * h) + chi;
}

double mesh_size_for_vertices(const DomainSpec& spec, int n) {
  // a·x² + b·x + χ = n with x = 1/h.
  const double a = 2 * domain_area(spec) / std::sqrt(3.0), b = domain_boundary_length(spec) / 2;
  const double c = 1.0 - static_cast<double>(spec.holes.size()) - n;
  const double x = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  return 1 / x;
}

}  // namespace rq
