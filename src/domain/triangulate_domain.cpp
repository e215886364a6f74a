// Triangulation of a planar domain with the Gmsh C++ API; cones and corners become vertices.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../cones/spec_json.h"
#include "../io/gmsh_session.h"
#include "ricciquad/core/error.h"
#include "ricciquad/domain/domain.h"
#include "ricciquad/domain/polygon.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {
namespace {

/// One closed boundary as Gmsh points joined by segments (polygon) or circle arcs (circle).
struct BoundaryLoop {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::vector<int>> corners;   // per point: indices into the spec's corner list
  bool circle = false;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
};

/// The polygon's points, with each listed corner either attached to a point it coincides with
/// or inserted into the edge it lies on; `placed` marks the corners taken here.
BoundaryLoop polygon_loop(const Eigen::MatrixXd& P, const std::vector<Eigen::Vector2d>& corners, double eps,
                          std::vector<bool>& placed) {
  const int n = static_cast<int>(P.rows());
  struct Insertion { int edge; double t; int corner; };
  std::vector<Insertion> inserted;
  std::vector<std::vector<int>> attached(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (placed[k]) continue;
    for (int i = 0; i < n && !placed[k]; ++i) {
      const Eigen::Vector2d a = P.row(i).transpose(), b = P.row((i + 1) % n).transpose(), p = corners[k];
      if (point_segment_distance(p, a, b) > eps) continue;
      placed[k] = true;
      if ((p - a).norm() <= eps) {
        attached[i].push_back(static_cast<int>(k));
      } else if ((p - b).norm() <= eps) {
        attached[(i + 1) % n].push_back(static_cast<int>(k));
      } else {
        inserted.push_back({i, (p - a).dot(b - a) / (b - a).squaredNorm(), static_cast<int>(k)});
      }
    }
  }
  std::sort(inserted.begin(), inserted.end(),
            [](const Insertion& x, const Insertion& y) { return x.edge != y.edge ? x.edge < y.edge : x.t < y.t; });
  BoundaryLoop out;
  std::size_t next = 0;
  for (int i = 0; i < n; ++i) {
    out.points.push_back(P.row(i).transpose());
    out.corners.push_back(attached[i]);
    const Eigen::Vector2d a = P.row(i).transpose(), b = P.row((i + 1) % n).transpose();
    for (; next < inserted.size() && inserted[next].edge == i; ++next) {
      const Eigen::Vector2d p = a + inserted[next].t * (b - a);
      if ((p - out.points.back()).norm() <= eps) {
        out.corners.back().push_back(inserted[next].corner);
      } else {
        out.points.push_back(p);
        out.corners.push_back({inserted[next].corner});
      }
    }
  }
  return out;
}

/// Points at angles 0, π/2, π, 3π/2 (so every arc is shorter than π, as Gmsh requires) plus one
/// per corner on the circle.
BoundaryLoop circle_loop(const DomainHole& h, const std::vector<Eigen::Vector2d>& corners, double eps,
                         std::vector<bool>& placed) {
  std::vector<std::pair<double, std::vector<int>>> at{{0.0, {}}, {M_PI / 2, {}}, {M_PI, {}}, {1.5 * M_PI, {}}};
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector2d d = corners[k] - h.center;
    if (placed[k] || std::fabs(d.norm() - h.radius) > eps) continue;
    placed[k] = true;
    double angle = std::atan2(d.y(), d.x());
    if (angle < 0) angle += 2 * M_PI;
    auto same = std::find_if(at.begin(), at.end(), [&](const auto& a) {
      const double gap = std::fabs(a.first - angle);
      return std::min(gap, 2 * M_PI - gap) * h.radius <= eps;
    });
    if (same != at.end()) {
      same->first = angle;
      same->second.push_back(static_cast<int>(k));
    } else {
      at.push_back({angle, {static_cast<int>(k)}});
    }
  }
  std::sort(at.begin(), at.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  BoundaryLoop loop;
  loop.circle = true;
  loop.center = h.center;
  for (const auto& [angle, ids] : at) {
    loop.points.push_back(h.center + h.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    loop.corners.push_back(ids);
  }
  return loop;
}

/// Runs `step`; anything Gmsh throws or records as an error becomes an E that says what failed.
template <class E, class Step>
void guarded(const std::string& what, Step step) {
  const std::string message = gmsh_failure(step);
  if (!message.empty())
    throw E("domain: Gmsh failed to " + what + " (" + message +
            "): check that holes, cones and corners are well separated compared to the mesh size");
}

/// One Gmsh run at uniform size h. Cones are embedded points; corners are points on the loops.
DomainMesh mesh_with_size(const DomainSpec& spec, const std::vector<BoundaryLoop>& loops, double h) {
  std::vector<int> corner_point(spec.cones.corner_list.size(), -1), cone_point(spec.cones.cones.size(), -1);
  int surface = -1;
  guarded<InputError>("build the domain geometry", [&] {
    gmsh::clear();
    gmsh::model::add("domain");
    std::vector<int> wires;
    for (const BoundaryLoop& loop : loops) {
      std::vector<int> points, curves;
      for (std::size_t i = 0; i < loop.points.size(); ++i) {
        points.push_back(gmsh::model::geo::addPoint(loop.points[i].x(), loop.points[i].y(), 0, h));
        for (int k : loop.corners[i]) corner_point[static_cast<std::size_t>(k)] = points.back();
      }
      const int center = loop.circle ? gmsh::model::geo::addPoint(loop.center.x(), loop.center.y(), 0, h) : -1;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const int a = points[i], b = points[(i + 1) % points.size()];
        curves.push_back(loop.circle ? gmsh::model::geo::addCircleArc(a, center, b) : gmsh::model::geo::addLine(a, b));
      }
      wires.push_back(gmsh::model::geo::addCurveLoop(curves));
    }
    surface = gmsh::model::geo::addPlaneSurface(wires);
    for (std::size_t i = 0; i < spec.cones.cones.size(); ++i) {
      const Eigen::Vector3d& p = *spec.cones.cones[i].position;
      cone_point[i] = gmsh::model::geo::addPoint(p.x(), p.y(), 0, h);
    }
    gmsh::model::geo::synchronize();
    if (!cone_point.empty()) gmsh::model::mesh::embed(0, cone_point, 2, surface);
  });

  std::vector<std::size_t> node_tags, triangle_tags, triangle_nodes;
  std::vector<double> coords, params;
  guarded<NumericalError>("triangulate the domain", [&] {
    gmsh::option::setNumber("Mesh.Algorithm", 6);   // Frontal-Delaunay
    gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::model::mesh::generate(2);
    gmsh::model::mesh::getNodes(node_tags, coords, params, -1, -1, false, false);
    gmsh::model::mesh::getElementsByType(2, triangle_tags, triangle_nodes, surface);
  });
  if (triangle_nodes.empty()) throw NumericalError("domain: Gmsh produced no triangles");

  // Compact numbering: referenced nodes in increasing tag order.
  std::size_t max_tag = 0;
  for (std::size_t t : node_tags) max_tag = std::max(max_tag, t);
  std::vector<int> index(max_tag + 1, -1), position_of(max_tag + 1, -1);
  for (std::size_t i = 0; i < node_tags.size(); ++i) position_of[node_tags[i]] = static_cast<int>(i);
  for (std::size_t t : triangle_nodes) {
    if (t > max_tag || position_of[t] < 0) throw NumericalError("domain: Gmsh returned a triangle with an unknown node");
    index[t] = 0;
  }
  DomainMesh out;
  int n = 0;
  for (std::size_t t = 0; t <= max_tag; ++t)
    if (index[t] == 0) index[t] = n++;
  out.V = Eigen::MatrixXd::Zero(n, 3);
  for (std::size_t t = 0; t <= max_tag; ++t)
    if (index[t] >= 0) out.V.row(index[t]) << coords[3 * position_of[t]], coords[3 * position_of[t] + 1], 0.0;
  const int nf = static_cast<int>(triangle_nodes.size() / 3);
  out.F.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) out.F(f, k) = index[triangle_nodes[3 * f + k]];
    const Eigen::Vector2d a = out.V.row(out.F(f, 0)).head<2>(), b = out.V.row(out.F(f, 1)).head<2>(),
                          c = out.V.row(out.F(f, 2)).head<2>();
    const double twice_area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::fabs(twice_area) <= 1e-12 * h * h)
      throw NumericalError("domain: Gmsh produced a degenerate triangle at " +
                           spec_json::format(Eigen::Vector3d(a.x(), a.y(), 0)) +
                           ": separate nearby cones, corners and holes more");
    if (twice_area < 0) std::swap(out.F(f, 1), out.F(f, 2));
  }

  // The triangulation must be the domain: one manifold piece with one boundary loop per hole + 1.
  try {
    const Mesh check(n, out.F);
    const int chi = check.nVertices() - check.nEdges() + check.nFaces();
    if (chi != 1 - static_cast<int>(spec.holes.size()) || check.boundaryLoops().size() != spec.holes.size() + 1)
      throw NumericalError("domain: Gmsh's triangulation has Euler characteristic " + std::to_string(chi) + " and " +
                           std::to_string(check.boundaryLoops().size()) + " boundary loops instead of " +
                           std::to_string(1 - static_cast<int>(spec.holes.size())) + " and " +
                           std::to_string(spec.holes.size() + 1));
  } catch (const InputError& e) {
    throw NumericalError(std::string("domain: Gmsh's triangulation is not a manifold mesh (") + e.what() + ")");
  }

  // Each cone and corner is the node Gmsh placed on its geometric point.
  const auto vertex_of_point = [&](int point) {
    std::vector<std::size_t> tags;
    std::vector<double> xyz, uvw;
    guarded<NumericalError>("find a cone's vertex", [&] { gmsh::model::mesh::getNodes(tags, xyz, uvw, 0, point); });
    if (tags.size() != 1 || tags[0] > max_tag || index[tags[0]] < 0)
      throw NumericalError("domain: Gmsh did not make point " + std::to_string(point) + " a mesh vertex");
    return index[tags[0]];
  };
  out.cones = spec.cones;
  for (std::size_t i = 0; i < out.cones.cones.size(); ++i) {
    out.cones.cones[i].vertex = vertex_of_point(cone_point[i]);
    out.cones.cones[i].position.reset();
  }
  for (std::size_t i = 0; i < out.cones.corner_list.size(); ++i) {
    out.cones.corner_list[i].vertex = vertex_of_point(corner_point[i]);
    out.cones.corner_list[i].position.reset();
  }
  return out;
}

}  // namespace

DomainMesh triangulate_domain(const DomainSpec& spec, const ProgressSink& progress) {
  check_domain_spec(spec, "domain");
  const double eps = domain_tolerance(spec);

  std::vector<Eigen::Vector2d> corners;
  for (const ConeEntry& c : spec.cones.corner_list) corners.push_back(c.position->head<2>());
  std::vector<bool> placed(corners.size(), false);
  std::vector<BoundaryLoop> loops{polygon_loop(spec.outer, corners, eps, placed)};
  for (const DomainHole& h : spec.holes)
    loops.push_back(h.polygon.rows() > 0 ? polygon_loop(h.polygon, corners, eps, placed)
                                         : circle_loop(h, corners, eps, placed));
  for (std::size_t k = 0; k < placed.size(); ++k)
    if (!placed[k])
      throw InputError("domain: corners[" + std::to_string(k) + "] at " + spec_json::format(*spec.cones.corner_list[k].position) +
                       " is not on the domain boundary");

  // Gmsh's Frontal-Delaunay edges come out shorter than the requested size (measured: 4–5% more
  // vertices than the equilateral estimate on the examples), so the size asked for is scaled; the
  // examples then land within 1% of 10,500, a unit square within 3% of 2,000.
  constexpr double kGmshSizeFactor = 1.015;
  const auto size_for = [&](double n) { return kGmshSizeFactor * mesh_size_for_vertices(spec, static_cast<int>(n)); };
  double h = spec.mesh_size > 0 ? spec.mesh_size : size_for(spec.target_vertices);
  // A size beyond the domain's extent asks for the coarsest mesh, and Gmsh returns degenerate
  // triangles for sizes many orders larger (a mesh_size of 1e10 on a unit square): cap it.
  h = std::min(h, (spec.outer.colwise().maxCoeff() - spec.outer.colwise().minCoeff()).norm());
  if (expected_vertices(spec, h) > kMaxDomainVertices)
    throw InputError("domain: mesh size " + spec_json::format(h) + " would give more than " +
                     std::to_string(kMaxDomainVertices) + " vertices: use a larger mesh_size");
  const GmshSession session;
  if (progress) progress("domain: meshing with Gmsh at size " + spec_json::format(h));
  DomainMesh mesh = mesh_with_size(spec, loops, h);
  if (spec.target_vertices > 0) {
    const double ratio = static_cast<double>(mesh.V.rows()) / spec.target_vertices;
    if (std::fabs(ratio - 1) > 0.05) {
      // Ask for the count that, off by the same ratio, lands on the target. (Gmsh's count jumps by
      // a few percent between nearby sizes, so aiming closer than 5% is not worth a third run.)
      h = size_for(std::round(spec.target_vertices / ratio));
      if (progress)
        progress("domain: " + std::to_string(mesh.V.rows()) + " vertices, remeshing at size " + spec_json::format(h));
      mesh = mesh_with_size(spec, loops, h);
    }
  }
  if (progress)
    progress("domain: " + std::to_string(mesh.V.rows()) + " vertices, " + std::to_string(mesh.F.rows()) + " triangles");
  return mesh;
}

}  // namespace rq
