// Mesh writers (OBJ, OFF, PLY ascii; the finite-element formats MSH, VTK, VTU, Abaqus INP; OBJ
// with per-corner uv; OBJ polylines), all through write_file_atomically. Every value is checked
// before the first byte is written.
#include "ricciquad/io/write_mesh.h"

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "ricciquad/core/error.h"
#include "ricciquad/io/element_formats.h"
#include "ricciquad/io/file_extension.h"
#include "ricciquad/io/number_text.h"

namespace rq {

namespace {

/// Throws unless M is #rows×cols with finite entries; `what` names a row ("vertex", "uv row").
void require_finite(const std::string& path, const Eigen::MatrixXd& M, Eigen::Index cols,
                    const std::string& what) {
  if (M.cols() != cols)
    throw InputError("cannot write " + path + ": " + what + " values must have " + std::to_string(cols) +
                     " columns, got " + std::to_string(M.cols()));
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < cols; ++c)
      if (!std::isfinite(M(r, c)))
        throw InputError("cannot write " + path + ": " + what + " " + std::to_string(r) +
                         " has a non-finite value; nothing was written");
}

/// Throws unless F is #F×3 or #F×4 with indices into n_vertices vertices.
void require_faces(const std::string& path, const Eigen::MatrixXi& F, Eigen::Index n_vertices) {
  if (F.cols() != 3 && F.cols() != 4)
    throw InputError("cannot write " + path + ": faces must be triangles or quads (#F×3 or #F×4), got #F×" +
                     std::to_string(F.cols()));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (Eigen::Index k = 0; k < F.cols(); ++k)
      if (F(f, k) < 0 || F(f, k) >= n_vertices)
        throw InputError("cannot write " + path + ": face " + std::to_string(f) + " refers to vertex " +
                         std::to_string(F(f, k)) + ", but there are " + std::to_string(n_vertices) +
                         " vertices");
}

std::string obj_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, bool with_uv) {
  std::string out;
  for (Eigen::Index v = 0; v < V.rows(); ++v) append_row(out, "v", V, v);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    out += 'f';
    for (Eigen::Index k = 0; k < F.cols(); ++k) {
      out += ' ';
      append_integer(out, F(f, k) + 1LL);
      if (with_uv) {
        out += '/';
        append_integer(out, f * F.cols() + k + 1);
      }
    }
    out += '\n';
  }
  return out;
}

/// Vertex lines "x y z" then face lines "k i_1 ... i_k": the body shared by OFF and ascii PLY.
std::string off_body(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string out;
  for (Eigen::Index v = 0; v < V.rows(); ++v) append_row(out, "", V, v);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    append_integer(out, F.cols());
    for (Eigen::Index k = 0; k < F.cols(); ++k) {
      out += ' ';
      append_integer(out, F(f, k));
    }
    out += '\n';
  }
  return out;
}

std::string off_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  return "OFF\n" + std::to_string(V.rows()) + " " + std::to_string(F.rows()) + " 0\n" + off_body(V, F);
}

std::string ply_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  return "ply\nformat ascii 1.0\ncomment written by ricciquad\nelement vertex " + std::to_string(V.rows()) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(F.rows()) +
         "\nproperty list uchar int vertex_indices\nend_header\n" + off_body(V, F);
}

/// Whether `extension` (lower-cased, with its dot) names a finite-element format.
bool is_element_format(const std::string& extension) {
  return extension == ".msh" || extension == ".vtk" || extension == ".vtu" || extension == ".inp";
}

/// Refuses a finite-element extension for `what`, which only OBJ can hold.
void require_obj_content(const std::string& path, const std::string& what) {
  if (is_element_format(lowercase_extension(path)))
    throw InputError("cannot write " + path + ": " + what + " cannot be written as " + lowercase_extension(path) +
                     " (use .obj)");
}

void write_text(const std::string& path, const std::string& text) {
  write_file_atomically(
      path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

}  // namespace

void write_mesh(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                const std::vector<int>& surface_tags, const std::vector<CadCurveEdges>& curve_edges) {
  const std::string extension = lowercase_extension(path);
  const bool element_format = is_element_format(extension);
  if (extension != ".obj" && extension != ".off" && extension != ".ply" && !element_format)
    throw InputError("cannot write " + path + ": unknown extension " +
                     (extension.empty() ? std::string("(none)") : extension) +
                     " (use .obj .off .ply .msh .vtk .vtu .inp)");
  require_finite(path, V, 3, "vertex");
  require_faces(path, F, V.rows());
  if (!surface_tags.empty() && surface_tags.size() != static_cast<std::size_t>(F.rows()))
    throw std::logic_error("internal error: cannot write " + path + ": " + std::to_string(surface_tags.size()) +
                           " CAD surface tags for " + std::to_string(F.rows()) + " faces");
  if (element_format) {
    MeshGroups groups = group_boundary_loops(path, V, F);
    groups.face_surface = surface_tags;
    groups.cad_curves = curve_edges;
    for (const CadCurveEdges& curve : curve_edges)
      for (const auto& e : curve.edges)
        if (e[0] < 0 || e[1] < 0 || e[0] >= V.rows() || e[1] >= V.rows() || e[0] == e[1])
          throw std::logic_error("internal error: cannot write " + path + ": CAD curve " + std::to_string(curve.tag) +
                                 " has an edge that is not between two vertices of the mesh");
    if (extension == ".msh")
      write_text(path, msh_text(V, groups));
    else if (extension == ".vtk")
      write_text(path, vtk_legacy_text(V, groups));
    else if (extension == ".vtu")
      write_text(path, vtu_text(V, groups));
    else
      write_text(path, inp_text(V, groups));
  } else if (extension == ".obj") {
    write_text(path, obj_text(V, F, false));
  } else if (extension == ".off") {
    write_text(path, off_text(V, F));
  } else {
    write_text(path, ply_text(V, F));
  }
}

void write_obj_with_uv(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                       const Eigen::MatrixXd& uv) {
  require_obj_content(path, "a mesh with per-corner uv");
  require_finite(path, V, 3, "vertex");
  require_faces(path, F, V.rows());
  require_finite(path, uv, 2, "uv row");
  if (uv.rows() != F.rows() * F.cols())
    throw InputError("cannot write " + path + ": expected one uv row per face corner (" +
                     std::to_string(F.rows() * F.cols()) + "), got " + std::to_string(uv.rows()));
  std::string text;
  for (Eigen::Index r = 0; r < uv.rows(); ++r) append_row(text, "vt", uv, r);
  text += obj_text(V, F, true);
  write_text(path, text);
}

void write_polylines_obj(const std::string& path, const std::vector<Eigen::MatrixXd>& polylines) {
  require_obj_content(path, "polylines");
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    require_finite(path, polylines[i], 3, "polyline " + std::to_string(i) + " point");
    if (polylines[i].rows() < 2)
      throw InputError("cannot write " + path + ": polyline " + std::to_string(i) + " has " +
                       std::to_string(polylines[i].rows()) + " points (a polyline needs at least 2)");
  }
  std::string points, lines;
  long long next_vertex = 1;
  for (const Eigen::MatrixXd& polyline : polylines) {
    lines += 'l';
    for (Eigen::Index r = 0; r < polyline.rows(); ++r) {
      append_row(points, "v", polyline, r);
      lines += ' ';
      append_integer(lines, next_vertex++);
    }
    lines += '\n';
  }
  write_text(path, points + lines);
}

}  // namespace rq
