// Planar domain specs (docs/design.md §2): parsing and geometric validation.
#include <cmath>
#include <string>

#include "../cones/spec_json.h"
#include "ricciquad/core/error.h"
#include "ricciquad/domain/domain.h"
#include "ricciquad/domain/polygon.h"

namespace rq {
namespace {

using spec_json::format;

std::string point_text(const Eigen::Vector2d& p) { return "(" + format(p.x()) + ", " + format(p.y()) + ")"; }

/// Coordinates beyond this bound are refused, so areas and lengths never overflow.
constexpr double kMaxCoordinate = 1e9;

Eigen::Vector2d point2(const nlohmann::json& value, const std::string& context) {
  const Eigen::Vector3d p = spec_json::point(value, context);
  if (p.z() != 0) throw InputError(context + " must be a planar point [x, y] (z = 0), got " + value.dump());
  return p.head<2>();
}

Eigen::MatrixXd polygon(const nlohmann::json& value, const std::string& context) {
  if (!value.is_array())
    throw InputError(context + " must list at least 3 points [[x, y], ...], got " + value.dump());
  Eigen::MatrixXd P(static_cast<int>(value.size()), 2);
  for (std::size_t i = 0; i < value.size(); ++i)
    P.row(static_cast<int>(i)) = point2(value[i], context + "[" + std::to_string(i) + "]").transpose();
  return P;
}

void check_polygon(const Eigen::MatrixXd& P, const std::string& context) {
  if (P.rows() < 3 || P.cols() != 2)
    throw InputError(context + " must list at least 3 points [[x, y], ...], got " + std::to_string(P.rows()) +
                     " point(s)");
  if (!P.allFinite() || P.cwiseAbs().maxCoeff() > kMaxCoordinate)
    throw InputError(context + " has a coordinate that is not finite or beyond ±1e9: rescale the domain");
  const int n = static_cast<int>(P.rows());
  for (int i = 0; i < n; ++i)
    if (P.row(i) == P.row((i + 1) % n))
      throw InputError(context + ": point " + std::to_string((i + 1) % n) + " repeats point " + std::to_string(i) +
                       " " + point_text(P.row(i).transpose()) + ": remove the duplicate");
  if (const auto cross = polygon_self_intersection(P)) {
    const auto [a, b] = *cross;
    throw InputError(context + " is self-intersecting: edge " + std::to_string(a) + " (point " + std::to_string(a) +
                     " → " + std::to_string((a + 1) % n) + ") meets edge " + std::to_string(b) + " (point " +
                     std::to_string(b) + " → " + std::to_string((b + 1) % n) +
                     "): reorder the points so the outline does not cross itself");
  }
  if (polygon_signed_area(P) == 0) throw InputError(context + " has zero area: its points are collinear");
}

DomainHole hole(const nlohmann::json& value, const std::string& context) {
  spec_json::require_known_keys(value, context, {"polygon", "circle"});
  if (value.contains("polygon") == value.contains("circle"))
    throw InputError(context + " must have exactly one of \"polygon\" or \"circle\"");
  DomainHole h;
  if (value.contains("polygon")) {
    h.polygon = polygon(value["polygon"], context + ".polygon");
    return h;
  }
  const nlohmann::json& c = value["circle"];
  spec_json::require_known_keys(c, context + ".circle", {"center", "radius"});
  if (!c.contains("center") || !c.contains("radius"))
    throw InputError(context + ".circle needs \"center\": [x, y] and \"radius\": r");
  h.center = point2(c["center"], context + ".circle.center");
  h.radius = spec_json::number(c["radius"], context + ".circle.radius");
  return h;
}

/// Distance from q to the hole's boundary, negative inside the hole.
double signed_distance_to_hole(const DomainHole& h, const Eigen::Vector2d& q) {
  if (h.polygon.rows() == 0) return (q - h.center).norm() - h.radius;
  const double d = distance_to_polygon(h.polygon, q);
  return point_in_polygon(h.polygon, q) ? -d : d;
}

/// Whether an edge of A crosses or touches an edge of B, or the outlines come within `eps` (for
/// outlines that do not cross, a closest pair of points has a vertex of A or of B in it).
bool outlines_meet(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double eps) {
  for (int i = 0; i < A.rows(); ++i)
    for (int j = 0; j < B.rows(); ++j)
      if (segments_intersect(A.row(i).transpose(), A.row((i + 1) % A.rows()).transpose(), B.row(j).transpose(),
                             B.row((j + 1) % B.rows()).transpose()))
        return true;
  for (int i = 0; i < A.rows(); ++i)
    if (distance_to_polygon(B, A.row(i).transpose()) <= eps) return true;
  for (int j = 0; j < B.rows(); ++j)
    if (distance_to_polygon(A, B.row(j).transpose()) <= eps) return true;
  return false;
}

/// Refuses a simple polygon whose point comes within `eps` of an edge it is not on: a spike or
/// wedge thinner than the tolerance, which the triangulation cannot resolve.
void check_clearance(const Eigen::MatrixXd& P, const std::string& context, double eps) {
  const int n = static_cast<int>(P.rows());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      if (j == k || (j + 1) % n == k) continue;   // the two edges at point k
      const double d = point_segment_distance(P.row(k).transpose(), P.row(j).transpose(), P.row((j + 1) % n).transpose());
      if (d <= eps)
        throw InputError(context + ": point " + std::to_string(k) + " " + point_text(P.row(k).transpose()) + " is " +
                         format(d) + " from edge " + std::to_string(j) + " (point " + std::to_string(j) + " → " +
                         std::to_string((j + 1) % n) + "), within the tolerance " + format(eps) +
                         ": the outline nearly touches itself; move the point away or remove it");
    }
}

/// Whether two holes overlap or touch (closer than `eps`).
bool holes_meet(const DomainHole& a, const DomainHole& b, double eps) {
  const bool ca = a.polygon.rows() == 0, cb = b.polygon.rows() == 0;
  if (ca && cb) return (a.center - b.center).norm() <= a.radius + b.radius + eps;
  // A polygon inside a circle has its outline within the radius, so one distance test suffices.
  if (ca) return signed_distance_to_hole(b, a.center) <= a.radius + eps;
  if (cb) return signed_distance_to_hole(a, b.center) <= b.radius + eps;
  return outlines_meet(a.polygon, b.polygon, eps) || point_in_polygon(a.polygon, b.polygon.row(0).transpose()) ||
         point_in_polygon(b.polygon, a.polygon.row(0).transpose());
}

void require_inside_outer(const DomainSpec& spec, const DomainHole& h, const std::string& label, double eps) {
  const bool circle = h.polygon.rows() == 0;
  const bool inside = circle ? point_in_polygon(spec.outer, h.center) &&
                                   distance_to_polygon(spec.outer, h.center) > h.radius + eps
                             : !outlines_meet(spec.outer, h.polygon, eps) && point_in_polygon(spec.outer, h.polygon.row(0).transpose());
  if (!inside)
    throw InputError(label + " is not strictly inside the outer polygon: move or shrink it so it "
                     "stays clear of the outer boundary");
}

/// Distance from q to the nearest boundary of the domain, negative outside the domain.
double signed_distance_to_boundary(const DomainSpec& spec, const Eigen::Vector2d& q) {
  double d = distance_to_polygon(spec.outer, q);
  if (!point_in_polygon(spec.outer, q)) d = -d;
  for (const DomainHole& h : spec.holes) d = std::min(d, signed_distance_to_hole(h, q));
  return d;
}

void check_cone_positions(const DomainSpec& spec, const std::string& where, double eps) {
  const auto planar = [&](const ConeEntry& e, const std::string& label) {
    if (e.vertex || !e.position)
      throw InputError(where + ": " + label + (e.vertex ? " gives a vertex index, unknown before meshing" : " has no position") +
                       ": give \"position\": [x, y]");
    if (e.position->z() != 0 || !e.position->allFinite())
      throw InputError(where + ": " + label + ".position must be a finite planar point (z = 0)");
    return Eigen::Vector2d(e.position->head<2>());
  };
  for (std::size_t i = 0; i < spec.cones.cones.size(); ++i) {
    const std::string label = "cones[" + std::to_string(i) + "]";
    const Eigen::Vector2d p = planar(spec.cones.cones[i], label);
    const double d = signed_distance_to_boundary(spec, p);
    if (d <= eps)
      throw InputError(where + ": " + label + " at " + point_text(p) +
                       (d < -eps ? " is outside the domain" : " is on the boundary") +
                       ": interior cones must lie strictly inside (boundary singularities go under \"corners\")");
    for (std::size_t j = 0; j < i; ++j)
      if ((spec.cones.cones[j].position->head<2>() - p).norm() <= eps)
        throw InputError(where + ": cones[" + std::to_string(j) + "] and " + label + " are both at " + point_text(p) +
                         ": keep one of them");
  }
  for (std::size_t i = 0; i < spec.cones.corner_list.size(); ++i) {
    const std::string label = "corners[" + std::to_string(i) + "]";
    const Eigen::Vector2d p = planar(spec.cones.corner_list[i], label);
    const double d = std::fabs(signed_distance_to_boundary(spec, p));
    if (d > eps)
      throw InputError(where + ": " + label + " at " + point_text(p) + " is " + format(d) +
                       " away from the domain boundary: corners must lie on the boundary (interior singularities go "
                       "under \"cones\")");
  }
}

}  // namespace

DomainSpec parse_domain_spec(const std::string& json_text, const std::string& where) {
  const std::string context = "domain spec " + where;
  const nlohmann::json root = spec_json::parse_text(json_text, where);
  spec_json::require_known_keys(root, context, {"outer", "holes", "mesh_size", "target_vertices", "cones", "corners"});
  DomainSpec spec;
  if (!root.contains("outer")) throw InputError(context + ": missing \"outer\": {\"polygon\": [[x, y], ...]}");
  spec_json::require_known_keys(root["outer"], context + ": outer", {"polygon"});
  if (!root["outer"].contains("polygon")) throw InputError(context + ": outer needs \"polygon\": [[x, y], ...]");
  spec.outer = polygon(root["outer"]["polygon"], context + ": outer.polygon");
  if (root.contains("holes")) {
    if (!root["holes"].is_array()) throw InputError(context + ": holes must be a list of {\"polygon\"} or {\"circle\"}");
    for (std::size_t i = 0; i < root["holes"].size(); ++i)
      spec.holes.push_back(hole(root["holes"][i], context + ": holes[" + std::to_string(i) + "]"));
  }
  spec.cones = spec_json::cone_members(root, context);

  const bool has_size = root.contains("mesh_size"), has_count = root.contains("target_vertices");
  if (has_size && has_count)
    throw InputError(context + ": give either \"mesh_size\" or \"target_vertices\", not both");
  if (has_size) {
    spec.mesh_size = spec_json::number(root["mesh_size"], context + ": mesh_size");
    if (!(spec.mesh_size > 0)) throw InputError(context + ": mesh_size must be > 0, got " + format(spec.mesh_size));
  } else {
    const double n = has_count ? spec_json::number(root["target_vertices"], context + ": target_vertices")
                               : kDefaultDomainVertices;
    if (n != std::floor(n) || n < 10 || n > kMaxDomainVertices)
      throw InputError(context + ": target_vertices must be an integer from 10 to " +
                       std::to_string(kMaxDomainVertices) + ", got " + format(n));
    spec.target_vertices = static_cast<int>(n);
  }
  check_domain_spec(spec, context);
  return spec;
}

void check_domain_spec(const DomainSpec& spec, const std::string& where) {
  check_polygon(spec.outer, where + ": outer.polygon");
  for (std::size_t i = 0; i < spec.holes.size(); ++i) {
    const DomainHole& h = spec.holes[i];
    const std::string label = where + ": holes[" + std::to_string(i) + "]";
    if (h.polygon.rows() > 0) {
      check_polygon(h.polygon, label + ".polygon");
    } else if (!(h.radius > 0) || h.radius > kMaxCoordinate || !h.center.allFinite() ||
               h.center.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      throw InputError(label + ".circle.radius must be > 0 (and at most 1e9, center within ±1e9), got " +
                       format(h.radius));
    }
  }
  const double eps = domain_tolerance(spec);
  check_clearance(spec.outer, where + ": outer.polygon", eps);
  for (std::size_t i = 0; i < spec.holes.size(); ++i) {
    if (spec.holes[i].polygon.rows() > 0)
      check_clearance(spec.holes[i].polygon, where + ": holes[" + std::to_string(i) + "].polygon", eps);
    require_inside_outer(spec, spec.holes[i], where + ": holes[" + std::to_string(i) + "]", eps);
    for (std::size_t j = 0; j < i; ++j)
      if (holes_meet(spec.holes[j], spec.holes[i], eps))
        throw InputError(where + ": holes[" + std::to_string(j) + "] and holes[" + std::to_string(i) +
                         "] overlap or touch: move them apart or make them smaller");
  }
  check_cone_positions(spec, where, eps);
  if ((spec.mesh_size > 0) == (spec.target_vertices > 0))
    throw InputError(where + ": set exactly one of mesh_size > 0 or target_vertices > 0");
  if (spec.target_vertices > kMaxDomainVertices)
    throw InputError(where + ": target_vertices must be at most " + std::to_string(kMaxDomainVertices));
  if (spec.mesh_size > 0) {
    const double n = expected_vertices(spec, spec.mesh_size);
    if (n > kMaxDomainVertices)
      throw InputError(where + ": mesh_size " + format(spec.mesh_size) + " would give about " + format(n) +
                       " vertices (limit " + std::to_string(kMaxDomainVertices) + "): use mesh_size ≥ " +
                       format(mesh_size_for_vertices(spec, kMaxDomainVertices)));
  }
}

double domain_tolerance(const DomainSpec& spec) {
  return 1e-6 * (spec.outer.colwise().maxCoeff() - spec.outer.colwise().minCoeff()).norm();
}

DomainSpec read_domain_spec(const std::string& path) { return parse_domain_spec(spec_json::read_file(path), path); }

}  // namespace rq
