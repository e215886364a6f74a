// The quad pipeline: flatten → skeleton → quantization → extraction → metrics → checks.
#include "ricciquad/pipeline/quad.h"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "ricciquad/core/error.h"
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

/// Per-quad unit normal of the input surface where the quad lies: the sum of the normals of
/// the input faces holding its four vertices (a vertex on a mesh vertex counts the area-weighted
/// normals around it). Exact where a nearest-triangle lookup is not: across thin walls.
Eigen::MatrixXd surface_normals_at_quads(const QuadMesh& quads, const Mesh& mesh, const Eigen::MatrixXd& V,
                                         const Eigen::MatrixXi& F) {
  auto face_normal = [&](int f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    return Eigen::Vector3d((b - a).cross(c - a));
  };
  auto point_normal = [&](const SurfacePoint& p) {
    if (p.vertex < 0) return face_normal(p.face).normalized();
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (Halfedge h : mesh.outgoingHalfedges(Vertex{p.vertex}))
      if (!mesh.isBoundary(h)) n += face_normal(mesh.face(h).idx);
    return n.normalized();
  };
  Eigen::MatrixXd normals(quads.Q.rows(), 3);
  for (int q = 0; q < quads.Q.rows(); ++q) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) n += point_normal(quads.points[static_cast<std::size_t>(quads.Q(q, j))]);
    normals.row(q) = n.normalized().transpose();
  }
  return normals;
}

}  // namespace

double uv_scale(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& uv) {
  const double surface = surface_area(V, F);
  double flat = 0;
  for (int f = 0; f < F.rows(); ++f) {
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
  r.flat = flatten(input, cones, flatten_options);
  r.seconds = r.flat.seconds;
  StageClock clock(r.seconds);
  const Mesh mesh(static_cast<int>(r.flat.V.rows()), r.flat.F);

  if (progress) progress("skeleton: tracing the separatrices of " + std::to_string(r.flat.cones.cones.size()) + " cones");
  TraceOptions trace;
  trace.boundary_features = boundary_features(mesh, r.flat.V, r.flat.cones.valence);
  r.skeleton = trace_skeleton(mesh, r.flat.seamless_layout, r.flat.cut, r.flat.cones.valence, trace);
  if (!r.skeleton.all_rectangles) {
    int others = 0;
    for (const SkeletonPatch& p : r.skeleton.patches) others += p.rectangle ? 0 : 1;
    throw NumericalError("skeleton: " + std::to_string(others) + " of " + std::to_string(r.skeleton.patches.size()) +
                         " patches are not rectangles (or nodes - arcs + patches != Euler characteristic); "
                         "the seamless map is not accurate enough to quantize, refine the mesh or move the cones");
  }
  clock.done("skeleton");

  r.uv_per_input_unit = uv_scale(r.flat.V, r.flat.F, r.flat.uv);
  const double h = target_size(options, r.skeleton, r.uv_per_input_unit, static_cast<int>(input.F.rows()));
  const double expected_quads = skeleton_uv_area(r.skeleton) / (h * h);
  if (expected_quads > kMaxQuads)
    throw InputError("quad: the requested size gives about " + std::to_string(static_cast<long long>(expected_quads)) +
                     " quads, more than " + std::to_string(static_cast<long long>(kMaxQuads)) +
                     "; use a larger --size or a smaller --faces");
  if (progress) progress("quantize: integer lengths of " + std::to_string(r.skeleton.arcs.size()) + " arcs");
  r.quantization = quantize_skeleton(r.skeleton, h);
  clock.done("quantize");

  if (progress) progress("extract: quad grids of " + std::to_string(r.skeleton.patches.size()) + " patches");
  r.quads = extract_quads(mesh, r.flat.V, r.flat.seamless_layout, r.skeleton, r.quantization);
  clock.done("extract");

  if (progress) progress("metrics: topology, quality and Hausdorff distance of " + std::to_string(r.quads.Q.rows()) + " quads");
  r.topology = quad_topology(r.quads.V, r.quads.Q);
  r.quality = quad_quality(r.quads.V, r.quads.Q, surface_normals_at_quads(r.quads, mesh, r.flat.V, r.flat.F));
  r.hausdorff = hausdorff_distance(r.quads.V, r.quads.Q, input.V, input.F);
  clock.done("metrics");

  r.total_seconds = r.flat.total_seconds + clock.total();
  require_valid_quad_mesh(r);
  return r;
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
                         std::to_string(r.quality.min_scaled_jacobian) + ")");
}

void write_quad_outputs(const QuadResult& result, const std::string& quad_path, const std::string& report_path,
                        const std::string& skeleton_path) {
  const std::string report = quad_report_json(result);   // refuses non-finite values before any write
  std::vector<std::string> written;
  try {
    write_mesh(quad_path, result.quads.V, result.quads.Q);
    written.push_back(quad_path);
    if (!skeleton_path.empty()) {
      write_polylines_obj(skeleton_path, skeleton_polylines(result.skeleton, result.flat.V));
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
