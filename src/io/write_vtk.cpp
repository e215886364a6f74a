// Legacy VTK and VTK XML (.vtu) ASCII text of a polygon mesh: the faces, one line cell per
// boundary edge, a "boundary_id" cell array and field data naming the ids.
#include <string_view>
#include <utility>
#include <vector>

#include "ricciquad/io/element_formats.h"
#include "ricciquad/io/number_text.h"
#include "ricciquad/metrics/polygon_edges.h"

namespace rq {

namespace {

constexpr int kVtkTriangle = 5, kVtkQuad = 9, kVtkLine = 3;

/// The cells both VTK formats write: the faces, then every loop's edges, with their ids.
struct VtkCells {
  std::vector<std::vector<int>> nodes;
  std::vector<int> types, boundary_ids;
};

VtkCells vtk_cells(const MeshGroups& groups) {
  const Eigen::MatrixXi& F = groups.F;
  VtkCells cells;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::vector<int>& face = cells.nodes.emplace_back();
    for (Eigen::Index k = 0; k < F.cols(); ++k) face.push_back(F(f, k));
    cells.types.push_back(F.cols() == 4 ? kVtkQuad : kVtkTriangle);
    cells.boundary_ids.push_back(0);
  }
  for (std::size_t l = 0; l < groups.loops.size(); ++l)
    for (int h : groups.loops[l].halfedges) {
      cells.nodes.push_back({polygon_halfedge_tail(F, h), polygon_halfedge_head(F, h)});
      cells.types.push_back(kVtkLine);
      cells.boundary_ids.push_back(static_cast<int>(l + 1));
    }
  return cells;
}

/// Every group name with its boundary_id: the surface 0, the loops 1…L.
std::vector<std::pair<std::string, int>> named_ids(const MeshGroups& groups) {
  std::vector<std::pair<std::string, int>> ids = {{groups.surface_name, 0}};
  for (std::size_t l = 0; l < groups.loops.size(); ++l)
    ids.emplace_back(groups.loops[l].name, static_cast<int>(l + 1));
  return ids;
}

/// Appends `values` separated by `separator`, then a newline.
template <class Values>
void append_integers(std::string& out, const Values& values, std::string_view separator = " ") {
  bool first = true;
  for (const auto v : values) {
    if (!first) out += separator;
    append_integer(out, v);
    first = false;
  }
  out += '\n';
}

}  // namespace

std::string vtk_legacy_text(const Eigen::MatrixXd& V, const MeshGroups& groups) {
  const VtkCells cells = vtk_cells(groups);
  const std::vector<std::pair<std::string, int>> ids = named_ids(groups);
  std::size_t size = 0;
  for (const std::vector<int>& cell : cells.nodes) size += cell.size() + 1;
  const std::string n = std::to_string(cells.nodes.size());
  std::string out = "# vtk DataFile Version 3.0\nricciquad mesh, boundary_id per cell\nASCII\n"
                    "DATASET UNSTRUCTURED_GRID\nFIELD FieldData " + std::to_string(ids.size()) + "\n";
  for (const auto& [name, id] : ids) out += name + " 1 1 int\n" + std::to_string(id) + "\n";
  out += "POINTS " + std::to_string(V.rows()) + " double\n";
  for (Eigen::Index v = 0; v < V.rows(); ++v) append_row(out, "", V, v);
  out += "CELLS " + n + " " + std::to_string(size) + "\n";
  for (const std::vector<int>& cell : cells.nodes) {
    append_integer(out, static_cast<long long>(cell.size()));
    out += ' ';
    append_integers(out, cell);
  }
  out += "CELL_TYPES " + n + "\n";
  append_integers(out, cells.types, "\n");
  out += "CELL_DATA " + n + "\nSCALARS boundary_id int 1\nLOOKUP_TABLE default\n";
  append_integers(out, cells.boundary_ids, "\n");
  return out;
}

std::string vtu_text(const Eigen::MatrixXd& V, const MeshGroups& groups) {
  const VtkCells cells = vtk_cells(groups);
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<UnstructuredGrid>\n<FieldData>\n";
  for (const auto& [name, id] : named_ids(groups))
    out += "<DataArray type=\"Int32\" Name=\"" + name + "\" NumberOfTuples=\"1\" format=\"ascii\">" +
           std::to_string(id) + "</DataArray>\n";
  out += "</FieldData>\n<Piece NumberOfPoints=\"" + std::to_string(V.rows()) + "\" NumberOfCells=\"" +
         std::to_string(cells.nodes.size()) + "\">\n<Points>\n" +
         "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Eigen::Index v = 0; v < V.rows(); ++v) append_row(out, "", V, v);
  out += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::vector<long long> offsets;
  for (const std::vector<int>& cell : cells.nodes) {
    append_integers(out, cell);
    offsets.push_back((offsets.empty() ? 0 : offsets.back()) + static_cast<long long>(cell.size()));
  }
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  append_integers(out, offsets, "\n");
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  append_integers(out, cells.types, "\n");
  out += "</DataArray>\n</Cells>\n<CellData Scalars=\"boundary_id\">\n"
         "<DataArray type=\"Int32\" Name=\"boundary_id\" format=\"ascii\">\n";
  append_integers(out, cells.boundary_ids, "\n");
  out += "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

}  // namespace rq
