// A PNG of a 3D mesh: fixed orthographic view, faces painted back to front, marked vertices on top.
#include "ricciquad/render/surface_sketch.h"

#include <cairo.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <utility>

#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/render/planar_picture.h"
#include "ricciquad/render/planar_style.h"
#include "cairo_files.h"

namespace rq {
namespace {

constexpr Rgb kFaceColour{186, 200, 224};   // light grey-blue, scaled by the shade
constexpr Rgb kEdgeColour{64, 64, 72};
constexpr Rgb kMarkColour{217, 26, 26};
constexpr double kAmbient = 0.35;           // shade of a face seen edge-on to the light

void set_colour(cairo_t* cr, const Rgb& c, double shade = 1) {
  cairo_set_source_rgb(cr, shade * c.r / 255.0, shade * c.g / 255.0, shade * c.b / 255.0);
}

/// The view: picture axes right and up, depth along `toward` (the viewer), and the fit.
struct SketchView {
  Eigen::Vector3d right, up, toward;
  Eigen::Vector2d centre;   // centre of the projected bounding box
  double scale = 1;         // pixels per mesh unit
  int width = 0, height = 0;

  Eigen::Vector2d to_picture(const Eigen::Vector3d& p) const {
    return {width / 2.0 + scale * (p.dot(right) - centre.x()), height / 2.0 - scale * (p.dot(up) - centre.y())};
  }
};

SketchView sketch_view(const Eigen::MatrixXd& V, int width_px) {
  SketchView view;
  view.toward = Eigen::Vector3d(kSketchView[0], kSketchView[1], kSketchView[2]).normalized();
  view.right = Eigen::Vector3d::UnitZ().cross(view.toward).normalized();
  view.up = view.toward.cross(view.right);
  const Eigen::VectorXd x = V * view.right, y = V * view.up;
  const Eigen::Vector2d lo(x.minCoeff(), y.minCoeff()), hi(x.maxCoeff(), y.maxCoeff()), extent = hi - lo;
  if (!(extent.maxCoeff() > 1e-12 * V.cwiseAbs().maxCoeff()))
    throw InputError("sketch: all " + std::to_string(V.rows()) +
                     " vertices project to one point; the faces have no area");
  const double margin = kMargin * width_px;
  view.centre = (lo + hi) / 2;
  view.width = width_px;
  view.scale = extent.x() > 0 ? (width_px - 2 * margin) / extent.x() : HUGE_VAL;
  const double height = std::round(extent.y() * view.scale + 2 * margin);
  view.height = static_cast<int>(std::clamp(height, double(kMinPngWidth), double(kMaxPngSide)));
  if (height > kMaxPngSide) view.scale = (kMaxPngSide - 2 * margin) / extent.y();   // shrink to fit
  return view;
}

void require_sketchable(const Eigen::MatrixXd& V, const Eigen::MatrixXi& faces, const std::vector<int>& marked,
                        int width_px) {
  if (width_px < kMinPngWidth || width_px > kMaxPngSide)
    throw InputError("sketch: the PNG width must be " + std::to_string(kMinPngWidth) + " to " +
                     std::to_string(kMaxPngSide) + " pixels, got " + std::to_string(width_px));
  if (V.rows() == 0 || faces.rows() == 0)
    throw InputError("sketch: the mesh is empty (" + std::to_string(faces.rows()) + " faces)");
  if (V.cols() != 3) throw InputError("sketch: V must have 3 columns (x y z), got " + std::to_string(V.cols()));
  if (!V.allFinite()) throw InputError("sketch: V has a non-finite coordinate (NaN or infinity)");
  if (faces.cols() != 3 && faces.cols() != 4)
    throw InputError("sketch: faces must have 3 (triangles) or 4 (quads) columns, got " + std::to_string(faces.cols()));
  if (faces.minCoeff() < 0 || faces.maxCoeff() >= V.rows())
    throw InputError("sketch: face indices run " + std::to_string(faces.minCoeff()) + ".." +
                     std::to_string(faces.maxCoeff()) + ", outside the vertices 0.." + std::to_string(V.rows() - 1));
  for (int v : marked)
    if (v < 0 || v >= V.rows())
      throw InputError("sketch: marked vertex " + std::to_string(v) + " is outside 0.." + std::to_string(V.rows() - 1));
}

void paint(cairo_t* cr, const SketchView& view, const Eigen::MatrixXd& V, const Eigen::MatrixXi& faces,
           const std::vector<int>& marked) {
  set_colour(cr, kBackgroundColour);
  cairo_paint(cr);
  const int k = static_cast<int>(faces.cols());
  const auto corner = [&](int f, int j) -> Eigen::Vector3d { return V.row(faces(f, j)).transpose(); };
  std::vector<std::pair<double, int>> order(faces.rows());   // (k × mean depth, face): far first once sorted
  for (int f = 0; f < faces.rows(); ++f) {
    order[f] = {0, f};
    for (int j = 0; j < k; ++j) order[f].first += corner(f, j).dot(view.toward);
  }
  std::sort(order.begin(), order.end());
  const Eigen::Vector3d light = Eigen::Vector3d(kSketchLight[0], kSketchLight[1], kSketchLight[2]).normalized();
  const double side = std::max(view.width, view.height);
  cairo_set_line_width(cr, std::max(0.5, 0.0015 * side));
  for (const auto& [depth, f] : order) {
    for (int j = 0; j < k; ++j) {
      const Eigen::Vector2d q = view.to_picture(corner(f, j));
      j == 0 ? cairo_move_to(cr, q.x(), q.y()) : cairo_line_to(cr, q.x(), q.y());
    }
    cairo_close_path(cr);
    // The cross product of the diagonals p2 − p0 and p(k−1) − p1: a quad's mean normal, and for a
    // triangle (p2 − p0) × (p2 − p1), its own normal.
    const Eigen::Vector3d n = (corner(f, 2) - corner(f, 0)).cross(corner(f, k - 1) - corner(f, 1));
    const double lambert = n.norm() > 0 ? std::abs(n.normalized().dot(light)) : 0;
    set_colour(cr, kFaceColour, kAmbient + (1 - kAmbient) * lambert);
    cairo_fill_preserve(cr);
    set_colour(cr, kEdgeColour);
    cairo_stroke(cr);
  }
  set_colour(cr, kMarkColour);
  for (int v : marked) {
    const Eigen::Vector2d q = view.to_picture(V.row(v).transpose());
    cairo_new_sub_path(cr);
    cairo_arc(cr, q.x(), q.y(), std::max(3.0, kConeRadius * side), 0, 2 * M_PI);
  }
  cairo_fill(cr);
  require_cairo_success(cairo_status(cr), "drawing");
}

}  // namespace

void write_surface_sketch_png(const Eigen::MatrixXd& V, const Eigen::MatrixXi& faces,
                              const std::vector<int>& marked_vertices, const std::string& path, int width_px) {
  require_sketchable(V, faces, marked_vertices, width_px);
  const SketchView view = sketch_view(V, width_px);
  write_png_file(path, view.width, view.height, [&](cairo_t* cr) { paint(cr, view, V, faces, marked_vertices); });
}

}  // namespace rq
