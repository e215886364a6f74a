// The quad pipeline: flatten → skeleton → quantization → extraction → metrics → checks.
#include "ricciquad/pipeline/quad.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ricciquad/core/error.h"
#include "ricciquad/extract/untangle.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/metrics/face_arrays.h"
#include "ricciquad/pipeline/report.h"
#include "stage_clock.h"

namespace rq {
namespace {

void require_seamless_layout(const QuadOptions& o) {
  if (o.flatten.layout != "seamless")
    throw InputError("quad: the quad pipeline needs the seamless layout, not \"" + o.flatten.layout + "\"");
}

/// Target quad edge length in uv units from the options (docs/design.md §9).
double target_size(const QuadOptions& o, const Skeleton& skeleton, double uv_per_unit, int input_faces) {
  if (o.size > 0) return o.size * uv_per_unit;
  if (o.faces > 0) return target_size_for_faces(skeleton, o.faces);
  return default_target_size(skeleton, input_faces);
}

/// A density factor as text with two decimals ("1.41").
std::string format_factor(double factor) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", factor);
  return text;
}

/// Where the inverted quads fold worst: the one on the input faces the seamless map distorts
/// most (σ1/σ2, face_distortion), its position and the cone nearest to it, as a sentence with what
/// to change. Strong distortion comes from cones far from where the surface's own holonomy puts
/// them; it is scale-free at a cone, so a finer grid does not unfold the quads there.
std::string fold_site(const QuadResult& r) {
  const Mesh& mesh = r.flat.map->mesh;
  const std::vector<FaceDistortion> distortion = face_distortion(mesh, r.flat.V, r.flat.map->layout);
  auto around_vertex = [&](int v) {
    double worst = 1;
    for (Halfedge h : mesh.outgoingHalfedges(Vertex{v}))
      if (!mesh.isBoundary(h)) worst = std::max(worst, distortion[static_cast<std::size_t>(mesh.face(h).idx)].ratio);
    return worst;
  };
  const bool flipped = r.flat.retriangulation.flipped();   // then face points name input faces: use their corners
  auto point_distortion = [&](const SurfacePoint& p) {
    if (p.vertex >= 0) return around_vertex(p.vertex);
    if (!flipped) return distortion[static_cast<std::size_t>(p.face)].ratio;
    return std::max({around_vertex(p.corners[0]), around_vertex(p.corners[1]), around_vertex(p.corners[2])});
  };
  int worst = -1;
  double worst_distortion = 0;
  for (int q = 0; q < r.quads.Q.rows(); ++q) {
    if (r.quality.scaled_jacobian[q] > 0) continue;
    double d = 1;
    for (int j = 0; j < 4; ++j) d = std::max(d, point_distortion(r.quads.points[static_cast<std::size_t>(r.quads.Q(q, j))]));
    if (worst < 0 || d > worst_distortion) worst = q, worst_distortion = d;
  }
  if (worst < 0) return "";
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int j = 0; j < 4; ++j) centre += r.quads.V.row(r.quads.Q(worst, j)).transpose() / 4;
  std::ostringstream out;
  out << "; the worst folds at (" << centre.x() << ", " << centre.y() << ", " << centre.z()
      << "), where the seamless map distorts squares by sigma1/sigma2 = " << format_factor(worst_distortion)
      << " (mean " << format_factor(r.flat.distortion.mean) << ")";
  const Cone* nearest = nullptr;
  for (const Cone& c : r.flat.cones.cones)
    if (!nearest || (c.position - centre).norm() < (nearest->position - centre).norm()) nearest = &c;
  if (nearest) out << ", nearest cone: vertex " << nearest->vertex << " (valence " << nearest->valence << ")";
  // A boundary corner whose prescribed angle is far from the input's: its quad must take the
  // input's angle there, whatever the map does.
  const Mesh surface(static_cast<int>(r.flat.V.rows()), input_surface_faces(r.flat));
  const VertexData<double> angle = angle_sums(surface, corner_angles(surface, edge_lengths(surface, r.flat.V)));
  std::set<int> at_fold;   // input vertices that are corners of folded quads
  for (int q = 0; q < r.quads.Q.rows(); ++q)
    for (int j = 0; j < 4 && r.quality.scaled_jacobian[q] <= 0; ++j)
      at_fold.insert(r.quads.points[static_cast<std::size_t>(r.quads.Q(q, j))].vertex);
  for (const Cone& c : r.flat.cones.cones) {
    const double degrees = angle[c.vertex] * 180 / M_PI;
    if (c.boundary && at_fold.count(c.vertex) && std::abs(degrees - 90.0 * c.valence) > 45)
      out << "; a folded quad has boundary corner vertex " << c.vertex << " of valence " << c.valence << " ("
          << 90 * c.valence << " degrees) where the boundary turns through " << std::lround(degrees)
          << " degrees: give that corner the valence nearest to its angle, or put the corner elsewhere";
  }
  out << ". Strong distortion comes from cones far from where the surface's holonomy puts them: move or add cones "
         "there, or let ricciquad place them (--cones auto)";
  return out.str();
}

/// The refusal for a skeleton whose integer lengths do not exist because an arc lies far below
/// the map's resolution: a node the tracer could not merge into the one it lies on (two
/// separatrices of a cone meeting it again). Empty when every arc is resolved.
std::string unresolved_arc_message(const Skeleton& skeleton, double resolution) {
  for (std::size_t a = 0; a < skeleton.arcs.size(); ++a) {
    const SkeletonArc& arc = skeleton.arcs[a];
    if (!(arc.uv_length < 1e-6 * resolution)) continue;
    const SkeletonNode& from = skeleton.nodes[static_cast<std::size_t>(arc.from)];
    const SkeletonNode& to = skeleton.nodes[static_cast<std::size_t>(arc.to)];
    const SkeletonNode& cone = from.kind == NodeKind::Cone ? from : to;
    std::ostringstream message;
    message << "skeleton: arc " << a << " from a " << node_kind_name(from.kind) << " to a " << node_kind_name(to.kind)
            << " is " << arc.uv_length / resolution
            << " map edges long: separatrices meet at a node the discrete map cannot resolve and no merge of them "
               "gives integer lengths; move ";
    if (cone.kind == NodeKind::Cone && cone.point.vertex >= 0) message << "the cone at vertex " << cone.point.vertex << " a little";
    else message << "the cones a little";
    return message.str();
  }
  return "";
}

/// The quad vertices of a flipped flattening moved from its intrinsic triangles to the input's.
void place_on_input_surface(const FlattenResult& flat, QuadMesh& quads) {
  quads.points = input_surface_points(flat, quads.points);
  for (std::size_t v = 0; v < quads.points.size(); ++v)
    quads.V.row(static_cast<Eigen::Index>(v)) = surface_position(quads.points[v], flat.V).transpose();
}

/// The skeleton with its polylines' points on the input surface (input_surface_points).
Skeleton on_input_surface(const FlattenResult& flat, Skeleton skeleton) {
  for (SkeletonArc& arc : skeleton.arcs) arc.points = input_surface_points(flat, arc.points);
  return skeleton;
}

}  // namespace

double uv_scale(const Eigen::MatrixXd& uv, double surface) {
  double flat = 0;
  for (Eigen::Index f = 0; f < uv.rows() / 3; ++f) {
    const Eigen::Vector2d p = uv.row(3 * f), q = uv.row(3 * f + 1), r = uv.row(3 * f + 2);
    const Eigen::Vector2d e1 = q - p, e2 = r - p;
    flat += 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
  }
  if (!(surface > 0) || !(flat > 0) || !std::isfinite(flat))
    throw NumericalError("quad: the surface or its uv map has no area; cannot relate --size to the uv map");
  return std::sqrt(flat / surface);
}

QuadResult quad_pipeline(const LoadedInput& input, const ConeSpec& cones, const QuadOptions& options) {
  const double quad_edge = target_quad_edge(input.V, input.F, options.size, options.faces);   // checks the sizes
  require_seamless_layout(options);
  const ProgressSink& progress = options.flatten.progress;
  QuadResult r;
  FlattenOptions flatten_options = options.flatten;
  if (!(flatten_options.auto_cones.target_edge > 0))   // automatic cones at the scale of the quads
    flatten_options.auto_cones.target_edge = quad_edge;
  if (flatten_options.remesh.enabled && !flatten_options.remesh.length)   // triangles half the quads' size
    flatten_options.remesh.length = quad_edge / 2;
  r.flat = flatten(input, cones, flatten_options);
  r.seconds = r.flat.seconds;
  StageClock clock(r.seconds);
  if (!r.flat.map) throw std::logic_error("internal error: quad: flatten returned no seamless map");
  const SeamlessMap& map = *r.flat.map;
  const Mesh& mesh = map.mesh;
  // After flips the quads are placed on the input's own triangles, and measured and untangled there.
  const bool flipped = r.flat.retriangulation.flipped();
  const Eigen::MatrixXi& surface_faces = input_surface_faces(r.flat);
  const Mesh surface = flipped ? Mesh(static_cast<int>(r.flat.V.rows()), surface_faces) : mesh;

  if (progress) progress("skeleton: tracing the separatrices of " + std::to_string(r.flat.cones.cones.size()) + " cones");
  TraceOptions trace;
  trace.boundary_features = boundary_features(mesh, r.flat.V, r.flat.cones.valence);
  r.skeleton = trace_skeleton(map, r.flat.cones.valence, trace);
  if (!r.skeleton.all_rectangles) {
    int others = 0;
    for (const SkeletonPatch& p : r.skeleton.patches) others += p.rectangle ? 0 : 1;
    throw NumericalError("skeleton: " + std::to_string(others) + " of " + std::to_string(r.skeleton.patches.size()) +
                         " patches are not rectangles (or nodes - arcs + patches != Euler characteristic); "
                         "the seamless map is not accurate enough to quantize, refine the mesh or move the cones");
  }
  clock.done("skeleton");

  r.uv_per_input_unit = uv_scale(r.flat.uv, surface_area(r.flat.V, surface_faces));
  const double requested = target_size(options, r.skeleton, r.uv_per_input_unit, static_cast<int>(input.F.rows()));
  const double area = skeleton_uv_area(r.skeleton);
  if (area / (requested * requested) > kMaxQuads)
    throw InputError("quad: the requested size gives about " +
                     std::to_string(static_cast<long long>(area / (requested * requested))) + " quads, more than " +
                     std::to_string(static_cast<long long>(kMaxQuads)) + "; use a larger --size or a smaller --faces");
  for (const double raise : kDensityRaises) {
    const double h = requested / raise;
    if (area / (h * h) > kMaxQuads) break;   // the last grid within the limit stands
    if (raise > 1 && progress)
      progress(std::to_string(r.quality.inverted) + " of " + std::to_string(r.quads.Q.rows()) +
               " quads folded; raising the density " + format_factor(raise) + "x in length");
    if (progress) progress("quantize: integer lengths of " + std::to_string(r.skeleton.arcs.size()) + " arcs");
    try {
      r.quantization = quantize_skeleton(r.skeleton, h);
    } catch (const std::logic_error&) {
      const std::string unresolved = unresolved_arc_message(r.skeleton, median_uv_edge_length(mesh, map.layout.uv));
      if (unresolved.empty()) throw;   // a skeleton of resolved arcs always has integer lengths
      throw NumericalError(unresolved);
    }
    clock.done("quantize");

    if (progress) progress("extract: quad grids of " + std::to_string(r.skeleton.patches.size()) + " patches");
    r.quads = extract_quads(map, r.flat.V, r.skeleton, r.quantization);
    if (flipped) place_on_input_surface(r.flat, r.quads);
    clock.done("extract");

    r.quality = quad_quality(r.quads.V, r.quads.Q, quad_surface_normals(r.quads, surface, r.flat.V));
    clock.done("metrics");
    r.untangling = Untangling{};   // nothing at or below the target: nothing to move
    if (!(r.quality.min_scaled_jacobian > UntangleOptions().target_jacobian)) {
      r.untangling = untangle_quads(r.quads, surface, r.flat.V, surface_faces);
      clock.done("untangle");
      r.quality = quad_quality(r.quads.V, r.quads.Q, quad_surface_normals(r.quads, surface, r.flat.V));
      clock.done("metrics");
    }
    if (raise == 1) r.inverted_at_requested_size = r.untangling.inverted_before;
    r.density_raise = raise;
    if (r.quality.inverted == 0) break;
  }
  if (r.density_raise > 1 && r.quality.inverted == 0)
    r.warnings.add(std::to_string(r.inverted_at_requested_size) +
                   " quads folded at the requested size; raised the density " + format_factor(r.density_raise) +
                   "x in length to " + std::to_string(r.quads.Q.rows()) + " quads");

  r.transitions = grid_transitions(r.quads);   // a broken integer grid is a bug of the extractor
  if (progress) progress("metrics: topology" + std::string(options.hausdorff ? " and Hausdorff distance" : "") + " of " +
                         std::to_string(r.quads.Q.rows()) + " quads");
  r.topology = quad_topology(r.quads.V, r.quads.Q);
  clock.done("metrics");

  r.total_seconds = r.flat.total_seconds + clock.total();
  if (options.hausdorff) measure_hausdorff(r, input);
  require_valid_quad_mesh(r);
  r.quad_cad_surface = quad_cad_surfaces(r.quads, input);
  r.quad_cad_curves = quad_cad_curves(r.quads, input);
  return r;
}

void measure_hausdorff(QuadResult& r, const LoadedInput& input) {
  if (r.hausdorff) return;
  StageClock clock(r.seconds);
  r.hausdorff = hausdorff_distance(r.quads.V, r.quads.Q, input.V, input.F);
  clock.done("metrics");   // added to the metrics stage's seconds
  r.total_seconds += clock.total();
}

void require_valid_quad_mesh(const QuadResult& r) {
  const QuadTopology& t = r.topology;
  const std::string what = "quad: refusing to write the quad mesh: ";
  if (!t.manifold)
    throw NumericalError(what + "it is not manifold (" + std::to_string(t.degenerate_quads) + " degenerate quads, " +
                         std::to_string(t.non_manifold_edges) + " non-manifold edges, " +
                         std::to_string(t.inconsistent_edges) + " inconsistently oriented edges, " +
                         std::to_string(t.non_manifold_vertices) + " pinched vertices)");
  if (!t.conforming)
    throw NumericalError(what + "it is not conforming (" + std::to_string(t.duplicated_vertices) +
                         " duplicated vertices, " + std::to_string(t.t_junctions) + " T-junctions)");
  const int loops = static_cast<int>(r.flat.input.boundary_loop_sizes.size());
  if (t.euler != r.flat.input.euler || t.boundary_loops != loops)
    throw NumericalError(what + "its Euler characteristic " + std::to_string(t.euler) + " and " +
                         std::to_string(t.boundary_loops) + " boundary loops differ from the input's " +
                         std::to_string(r.flat.input.euler) + " and " + std::to_string(loops));
  // Singular vertices: one per irregular cone of valence k (k quad edges inside; k + 1 at a
  // boundary corner, whose two boundary edges count too) and no other. A mismatch is a bug of
  // the tracer or the extractor, not of the input.
  std::map<int, int> interior, boundary;
  for (const Cone& c : r.flat.cones.cones)
    if (c.valence != (c.boundary ? 2 : 4)) ++(c.boundary ? boundary[c.valence + 1] : interior[c.valence]);
  auto irregular = [](const std::map<int, int>& histogram, int regular) {
    std::map<int, int> out;
    for (const auto& [valence, count] : histogram)
      if (valence != regular) out[valence] = count;
    return out;
  };
  if (irregular(r.quality.interior_valence, 4) != interior || irregular(r.quality.boundary_valence, 3) != boundary)
    throw std::logic_error("internal error: quad: the quad mesh's singular vertices are not the " +
                           std::to_string(r.flat.cones.cones.size()) + " cones and corners it was made for");
  if (r.quality.inverted > 0)
    throw NumericalError(what + std::to_string(r.quality.inverted) + " of " + std::to_string(r.quads.Q.rows()) +
                         " quads are inverted (scaled Jacobian <= 0, minimum " +
                         std::to_string(r.quality.min_scaled_jacobian) + ")" +
                         (r.density_raise > 1 ? " even at " + format_factor(r.density_raise) + "x the density" : "") +
                         fold_site(r));
}

void write_quad_outputs(const QuadResult& result, const std::string& quad_path, const std::string& report_path,
                        const std::string& skeleton_path) {
  const std::string report = quad_report_json(result);   // refuses non-finite values before any write
  std::vector<std::string> written;
  try {
    write_mesh(quad_path, result.quads.V, result.quads.Q, result.quad_cad_surface, result.quad_cad_curves);
    written.push_back(quad_path);
    if (!skeleton_path.empty()) {
      write_polylines_obj(skeleton_path, skeleton_polylines(on_input_surface(result.flat, result.skeleton), result.flat.V));
      written.push_back(skeleton_path);
    }
    if (!report_path.empty())
      write_file_atomically(report_path, [&](std::ostream& out) { out << report << "\n"; });
  } catch (...) {
    std::error_code ignored;
    for (const std::string& path : written) std::filesystem::remove(path, ignored);   // a failed run leaves no file
    throw;
  }
}

}  // namespace rq
