// The flatten pipeline: cones → (adaptively refined) Ricci flow → cut graph → layout → holonomy.
#include "ricciquad/pipeline/flatten.h"

#include <filesystem>

#include "ricciquad/cones/region_gauss_bonnet.h"
#include "ricciquad/cones/sector_valences.h"
#include "ricciquad/conformal/adaptive_ricci_flow.h"
#include "ricciquad/conformal/flip_correspondence.h"
#include "ricciquad/core/error.h"
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/field/smoothest_field.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/metrics/face_arrays.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/isotropic_remesh.h"
#include "ricciquad/pipeline/report.h"
#include "stage_clock.h"

namespace rq {
namespace {

/// The cones on a rebuilt, refined or flipped triangulation over the same first vertices: the
/// same cones and valences (new vertices are regular), the sectors with the valences they had.
/// Nothing is rounded again: input angles on other triangles (intrinsic chords after flips)
/// could round a sector, and with it a vertex's valence, differently.
ConeSet resolve_again(const ConeSet& cones, const Mesh& mesh, const Eigen::MatrixXd& V, const EdgeData<char>& feature) {
  ConeSet again;
  again.cones = cones.cones;
  for (Cone& c : again.cones) c.position = V.row(c.vertex).transpose();
  again.valence = VertexData<int>(static_cast<std::size_t>(mesh.nVertices()), 4);
  again.target_angle = VertexData<double>(static_cast<std::size_t>(mesh.nVertices()), 0.0);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (v < static_cast<int>(cones.valence.size())) again.valence[v] = cones.valence[v];
    else if (mesh.isBoundary(Vertex{v})) again.valence[v] = 2;
    again.target_angle[v] = again.valence[v] * M_PI / 2;
  }
  again.sectors = carry_sector_valences(cones.sectors, mesh, V, feature);
  return again;
}

/// The interior halfedge of the first feature edge, or none: the layout aligns it with +u.
Halfedge first_feature_halfedge(const Mesh& mesh, const EdgeData<char>& feature) {
  for (int e = 0; e < static_cast<int>(feature.size()); ++e)
    if (feature[e]) return mesh.halfedge(Edge{e});
  return Halfedge{};
}

/// Cones and corners: where cut segments and boundary chains split (layout.h).
VertexData<char> singular_flags(const Mesh& mesh, const ConeSet& cones) {
  VertexData<char> singular(static_cast<std::size_t>(mesh.nVertices()), 0);
  for (const Cone& c : cones.cones)
    if (c.valence != (c.boundary ? 2 : 4)) singular[c.vertex] = 1;
  return singular;
}

Eigen::MatrixXd corner_uv_matrix(const Mesh& mesh, const Layout& layout) {
  Eigen::MatrixXd uv(mesh.nCorners(), 2);
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const Eigen::Vector2d& p = layout.uv[Corner{c}];
    if (!p.allFinite())
      throw NumericalError("layout: corner " + std::to_string(c) + " of face " + std::to_string(c / 3) +
                           " has a non-finite uv; the metric is degenerate there, refine the mesh near it");
    uv.row(c) = p.transpose();
  }
  return uv;
}

/// flatten of the remeshed input (FlattenOptions::remesh, remesh_input), its cones re-indexed;
/// the remeshing's time follows the load's.
FlattenResult flatten_remeshed(const LoadedInput& input, const ConeSpec& spec, FlattenOptions options) {
  if (!spec.features.empty())
    throw InputError("--remesh: the cone spec lists \"features\" by vertex index, which the remeshing renumbers; "
                     "drop --remesh, or let the sharp edges (--features ANGLE) find them on the remeshed surface");
  const double length = options.remesh.length ? *options.remesh.length : mean_edge_length(input.V, input.F);
  const RemeshedInput remeshed = remesh_input(input, spec, length, options.progress);
  options.remesh = {};
  options.initial_u = {};   // of the input's vertices, not the remeshed ones
  FlattenResult r = flatten(remeshed.input, remeshed.cones, options);
  r.remesh = remeshed.summary;
  r.input = topology(Mesh(static_cast<int>(input.V.rows()), input.F), input.V);   // of the file's mesh
  r.seconds.insert(r.seconds.begin() + 1, {"remesh", remeshed.summary.seconds});
  r.total_seconds += remeshed.summary.seconds;
  return r;
}

}  // namespace

double default_quad_edge(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double quads) {
  if (!(quads >= 1)) throw InputError("quad size: the quad count must be at least 1, got " + std::to_string(quads));
  return std::sqrt(surface_area(V, F) / quads);
}

double target_quad_edge(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double size, int faces) {
  if (size != 0 && faces != 0)
    throw InputError("quad size: both a size and a face count were given; pass only one of --size and --faces");
  if (!std::isfinite(size) || size < 0)
    throw InputError("quad size: --size must be a positive number (quad edge length in input units)");
  if (faces < 0) throw InputError("quad size: --faces must be a positive integer (approximate quad count)");
  if (size > 0) return size;
  return default_quad_edge(V, F, faces > 0 ? faces : std::max(1.0, 0.5 * static_cast<double>(F.rows())));
}

FlattenResult flatten(const LoadedInput& input, const ConeSpec& spec, const FlattenOptions& options) {
  if (options.layout != "ricci" && options.layout != "seamless")
    throw InputError("flatten: unknown layout \"" + options.layout + "\"; use seamless or ricci");
  if (options.remesh.enabled) return flatten_remeshed(input, spec, options);
  const ProgressSink& progress = options.progress;
  FlattenResult r;
  r.warnings = input.warnings;
  r.seconds.emplace_back("load", input.seconds);
  StageClock clock(r.seconds);

  Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  r.input = topology(mesh, input.V);
  r.cones_source = spec.source.empty() ? "spec" : spec.source;
  const double target_edge =
      options.auto_cones.target_edge > 0 ? options.auto_cones.target_edge : target_quad_edge(input.V, input.F, 0, 0);
  const InputFeatures found = input_features(input, spec, options.features, target_edge);
  r.features = found.all();
  ConeSpec chosen = spec;
  if (spec.automatic) {
    AutoConeOptions automatic = options.auto_cones;
    automatic.target_edge = target_edge;
    automatic.progress = progress;
    r.auto_cones = auto_cones_for_features(mesh, input.V, automatic, found, r.features, r.warnings);
    chosen = r.auto_cones->spec;
  }
  EdgeData<char> feature = feature_edge_flags(mesh, r.features);
  if (progress) progress("cones: resolving the cone spec and checking Gauss-Bonnet");
  ConeSet cones = resolve_cones(chosen, mesh, input.V, feature);
  require_gauss_bonnet(mesh, cones);
  require_region_gauss_bonnet(mesh, cones, feature);
  r.gauss_bonnet = gauss_bonnet(mesh, cones);
  clock.done("cones");

  if (progress) progress("conformal: Ricci flow on " + std::to_string(input.V.rows()) + " vertices");
  std::vector<std::pair<int, double>> cone_targets;
  for (const Cone& c : cones.cones) cone_targets.emplace_back(c.vertex, cones.target_angle[c.vertex]);
  RicciFlowOptions flow;
  flow.tolerance = options.flow_tolerance;
  flow.progress = progress;
  flow.initial_u = options.initial_u;
  flow.features = r.features;
  AdaptiveConeMetric adaptive = adaptive_ricci_flow(input.V, input.F, cone_targets, flow);
  r.refinement_vertices = static_cast<int>(adaptive.mesh.V.rows() - input.V.rows());
  r.refinement_rounds = adaptive.refinement_rounds;
  const bool flipped = !adaptive.flips.flips.empty();
  if (flipped || adaptive.mesh.F.rows() != input.F.rows()) {   // flipped or refined: another triangulation
    if (progress)
      progress(flipped ? "conformal: " + std::to_string(adaptive.flips.flips.size()) + " intrinsic Delaunay flips"
                       : "conformal: added " + std::to_string(r.refinement_vertices) +
                             " vertices where the metric needed them");
    if (flipped) {
      r.retriangulation.ricci = std::move(adaptive.flips);
      r.retriangulation.input_F = input.F;
      r.retriangulation.ricci_F = adaptive.mesh.F;
    }
    mesh = Mesh(static_cast<int>(adaptive.mesh.V.rows()), adaptive.mesh.F);
    r.features = carry_features_through_splits(r.features, mesh, adaptive.mesh.V);
    feature = feature_edge_flags(mesh, r.features);
    cones = resolve_again(cones, mesh, adaptive.mesh.V, feature);
  }
  r.V = std::move(adaptive.mesh.V);
  r.F = mesh.faces();
  r.metric = std::move(adaptive.metric);
  r.flow_tolerance = flow.tolerance;
  clock.done("conformal");

  if (progress) progress("cut: cutting to a disk through " + std::to_string(cones.cones.size()) + " cones");
  std::vector<int> interior_cones;   // boundary corners already lie on the cut surface's boundary
  for (const Cone& c : cones.cones)
    if (!c.boundary) interior_cones.push_back(c.vertex);
  CutGraph cut = cut_graph(mesh, r.metric.lengths, interior_cones);
  clock.done("cut");

  if (progress) progress("layout: laying out the cut surface");
  const VertexData<char> singular = singular_flags(mesh, cones);
  const Layout flat = layout(mesh, r.metric.lengths, cut, singular);
  r.uv = corner_uv_matrix(mesh, flat);
  r.layout = options.layout;
  clock.done("layout");

  r.holonomy = holonomy(mesh, cut, flat, singular);
  clock.done("holonomy");

  if (options.layout == "seamless") {
    if (progress) progress("seamless: deforming the metric to quarter-turn holonomy and aligned boundaries");
    SeamlessOptions deformation;
    deformation.progress = progress;
    r.holonomy_source = "rounded";
    if (spec.automatic) {
      deformation.holonomy_field = cross_field_with_valences(mesh, r.V, cones.valence, feature, cones.sectors);
      if (deformation.holonomy_field) r.holonomy_source = "field";
      else r.warnings.add("seamless: the cross field with the automatic cones did not reproduce their valences; "
                          "the handle and boundary rotations are rounded instead");
    }
    deformation.feature = feature;
    deformation.sectors = cones.sectors;
    r.seamless_metric = seamless_metric(mesh, r.metric.lengths, cones.target_angle, deformation);
    if (!r.seamless_metric.flips.flips.empty()) {
      // The deformation moved to its own triangulation: cut and lay out that one.
      if (progress) progress("seamless: " + std::to_string(r.seamless_metric.flips.flips.size()) + " Delaunay flips");
      if (!r.retriangulation.flipped()) {
        r.retriangulation.input_F = r.F;
        r.retriangulation.ricci_F = r.F;
      }
      r.retriangulation.seamless = r.seamless_metric.flips;
      mesh = seamless_mesh(mesh, r.seamless_metric);
      feature = feature_edge_flags(mesh, r.features);
      cones = resolve_again(cones, mesh, r.V, feature);
      r.F = mesh.faces();
      cut = cut_graph(mesh, r.seamless_metric.lengths, interior_cones);
    }
    Layout seamless = layout(mesh, r.seamless_metric.lengths, cut, singular, first_feature_halfedge(mesh, feature));
    r.uv = corner_uv_matrix(mesh, seamless);
    r.holonomy_after = holonomy(mesh, cut, seamless, singular);
    r.distortion = conformal_distortion(mesh, r.V, seamless);
    r.seamless = true;
    if (r.distortion.inverted > 0)
      throw NumericalError("seamless: " + std::to_string(r.distortion.inverted) +
                           " triangles are inverted in the seamless layout; refine the mesh or move the cones");
    r.map = seamless_map(std::move(mesh), std::move(cut), std::move(seamless), r.holonomy_after);
    if (any_feature(feature)) r.map->feature = std::move(feature);
    clock.done("seamless");
  }

  r.cones = std::move(cones);
  r.total_seconds = input.seconds + clock.total();
  return r;
}

std::vector<SurfacePoint> input_surface_points(const FlattenResult& result, const std::vector<SurfacePoint>& points) {
  const Retriangulation& t = result.retriangulation;
  if (!t.flipped()) return points;
  std::vector<FacePoint> on_faces;
  for (const SurfacePoint& p : points)
    if (p.vertex < 0) on_faces.push_back({p.face, p.bary});
  on_faces = map_through_metric_flips(static_cast<int>(result.F.rows()), t.seamless, on_faces);
  const Mesh ricci(static_cast<int>(result.V.rows()), t.ricci_F);
  Eigen::VectorXd u(ricci.nVertices());
  for (int v = 0; v < ricci.nVertices(); ++v) u[v] = result.metric.u[v];
  const std::vector<FacePoint> mapped = map_through_flips(ricci, t.ricci, u, on_faces);
  std::vector<SurfacePoint> out;
  out.reserve(points.size());
  std::size_t next = 0;
  for (const SurfacePoint& p : points) {
    if (p.vertex >= 0) {
      out.push_back(p);
      continue;
    }
    const FacePoint& m = mapped[next++];
    out.push_back(face_point(m.face, t.input_F.row(m.face).transpose(), m.bary));
  }
  return out;
}

const Eigen::MatrixXi& input_surface_faces(const FlattenResult& result) {
  return result.retriangulation.flipped() ? result.retriangulation.input_F : result.F;
}

void write_flatten_outputs(const FlattenResult& result, const std::string& obj_path, const std::string& report_path) {
  const std::string report = flatten_report_json(result);   // refuses non-finite values before any write
  write_obj_with_uv(obj_path, result.V, result.F, result.uv);
  if (report_path.empty()) return;
  try {
    write_file_atomically(report_path, [&](std::ostream& out) { out << report << "\n"; });
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(obj_path, ignored);   // a failed run leaves no output behind
    throw;
  }
}

}  // namespace rq
