// The scene JSON of the 3D view: checked shapes, finite values, reals with 7 significant digits.
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/io/number_text.h"
#include "ricciquad/viewer/html_view.h"

namespace rq {

namespace {

/// Appends x with 7 significant digits (the viewer draws in single precision).
void append_real(std::string& out, double x) { rq::append_real(out, x, 7); }

/// Throws InputError unless M has `cols` columns (when it has rows) and only finite entries;
/// row r is named "<what> r<of>" in the message ("surface vertex 3", "point 2 of skeleton polyline 1").
void require_finite(const Eigen::MatrixXd& M, Eigen::Index cols, const std::string& what, const std::string& of = "") {
  if (M.rows() > 0 && M.cols() != cols)
    throw InputError("3D view: each " + what + of + " needs " + std::to_string(cols) + " values, the scene has " +
                     std::to_string(M.cols()));
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c)
      if (!std::isfinite(M(r, c)))
        throw InputError("3D view: " + what + " " + std::to_string(r) + of +
                         " has a non-finite value; the result to draw is broken, nothing was written");
}

/// Throws InputError unless F has `cols` columns and indices into n_vertices vertices.
void require_indices(const Eigen::MatrixXi& F, Eigen::Index cols, Eigen::Index n_vertices, const std::string& what) {
  if (F.rows() > 0 && F.cols() != cols)
    throw InputError("3D view: each " + what + " needs " + std::to_string(cols) + " vertex indices, the scene has " +
                     std::to_string(F.cols()));
  for (Eigen::Index r = 0; r < F.rows(); ++r)
    for (Eigen::Index c = 0; c < F.cols(); ++c)
      if (F(r, c) < 0 || F(r, c) >= n_vertices)
        throw InputError("3D view: " + what + " " + std::to_string(r) + " uses vertex " + std::to_string(F(r, c)) +
                         ", outside 0.." + std::to_string(n_vertices - 1));
}

/// Throws InputError unless an optional per-element array is empty or has `expected` rows.
void require_rows(Eigen::Index rows, Eigen::Index expected, const std::string& what, const std::string& per) {
  if (rows != 0 && rows != expected)
    throw InputError("3D view: " + what + " has " + std::to_string(rows) + " rows, expected one per " + per + " (" +
                     std::to_string(expected) + ")");
}

void check_scene(const Scene& s) {
  if (s.V.rows() == 0 || s.F.rows() == 0)
    throw InputError("3D view: the scene has no surface (no vertices or no faces); nothing to draw");
  require_finite(s.V, 3, "surface vertex");
  require_indices(s.F, 3, s.V.rows(), "surface face");
  require_rows(s.uv.rows(), 3 * s.F.rows(), "the seamless map (uv)", "face corner");
  require_finite(s.uv, 2, "uv corner");
  require_rows(s.cross_field.rows(), s.F.rows(), "the cross field", "face");
  require_finite(s.cross_field, 3, "cross-field face");
  if (s.uv.rows() > 0 && !(std::isfinite(s.checker_size) && s.checker_size > 0))
    throw InputError("3D view: the scene has a seamless map but no checker size; set Scene::checker_size > 0");
  for (std::size_t c = 0; c < s.cones.size(); ++c)
    if (!s.cones[c].position.allFinite())
      throw InputError("3D view: cone " + std::to_string(c) + " has a non-finite position");
  for (std::size_t p = 0; p < s.skeleton.size(); ++p)
    require_finite(s.skeleton[p], 3, "point", " of skeleton polyline " + std::to_string(p));
  require_finite(s.quad_V, 3, "quad-mesh vertex");
  require_indices(s.quad_Q, 4, s.quad_V.rows(), "quad");
}

void append_value(std::string& out, double x) { append_real(out, x); }
void append_value(std::string& out, int x) { append_integer(out, x); }

/// Appends the entries of M (real or integer) row by row as one flat JSON array.
template <class Matrix>
void append_flat(std::string& out, const Matrix& M) {
  out += '[';
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      if (r > 0 || c > 0) out += ',';
      append_value(out, M(r, c));
    }
  out += ']';
}

void append_cones(std::string& out, const std::vector<SceneCone>& cones) {
  out += '[';
  for (std::size_t c = 0; c < cones.size(); ++c) {
    if (c > 0) out += ',';
    out += "{\"position\":";
    append_flat(out, Eigen::MatrixXd(cones[c].position.transpose()));
    out += ",\"valence\":";
    append_integer(out, cones[c].valence);
    out += cones[c].boundary ? ",\"boundary\":true}" : ",\"boundary\":false}";
  }
  out += ']';
}

void append_layer_flag(std::string& out, const char* name, bool shown, bool first = false) {
  if (!first) out += ',';
  out += '"';
  out += name;
  out += shown ? "\":true" : "\":false";
}

}  // namespace

std::string html_scene_json(const Scene& scene, const SceneLayers& layers) {
  check_scene(scene);
  std::string out = "{\"surface\":{\"vertices\":";
  append_flat(out, scene.V);
  out += ",\"faces\":";
  append_flat(out, scene.F);
  if (scene.uv.rows() > 0) {
    out += ",\"uv\":";
    append_flat(out, scene.uv);
  }
  out += '}';
  if (scene.uv.rows() > 0) {
    out += ",\"checker_size\":";
    append_real(out, scene.checker_size);
  }
  if (scene.cross_field.rows() > 0) {
    out += ",\"cross_field\":";
    append_flat(out, scene.cross_field);
  }
  if (!scene.cones.empty()) {
    out += ",\"cones\":";
    append_cones(out, scene.cones);
  }
  if (!scene.skeleton.empty()) {
    out += ",\"skeleton\":[";
    for (std::size_t p = 0; p < scene.skeleton.size(); ++p) {
      if (p > 0) out += ',';
      append_flat(out, scene.skeleton[p]);
    }
    out += ']';
  }
  if (scene.quad_Q.rows() > 0) {
    out += ",\"quads\":{\"vertices\":";
    append_flat(out, scene.quad_V);
    out += ",\"faces\":";
    append_flat(out, scene.quad_Q);
    out += '}';
  }
  out += ",\"layers\":{";
  append_layer_flag(out, "checkerboard", layers.checkerboard, true);
  append_layer_flag(out, "cross_field", layers.cross_field);
  append_layer_flag(out, "cones", layers.cones);
  append_layer_flag(out, "skeleton", layers.skeleton);
  append_layer_flag(out, "quads", layers.quads);
  out += "}}";
  return out;
}

}  // namespace rq
