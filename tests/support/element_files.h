// Readers of the finite-element files write_mesh writes (MSH through the Gmsh API; legacy VTK,
// VTU and Abaqus INP by small parsers of exactly what the writers emit), into one form the
// round-trip tests check. Header-only; the including test binary links Gmsh.
#pragma once
#include <gmsh.h>
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace rq::test {

/// A finite-element file as read back: nodes, faces with their element type, named groups.
struct ElementFile {
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::vector<int>> faces;                         // 0-based node indices
  std::set<std::string> face_types;                            // "3" (MSH), "9" (VTK), "CPS4" (Abaqus), …
  std::string surface_group;                                   // the group holding every face
  std::map<std::string, std::vector<std::array<int, 2>>> edges;   // boundary group → its edges
  std::map<std::string, std::set<int>> group_nodes;            // boundary group → its nodes
  std::map<std::string, int> group_faces;                      // Abaqus *ELSET sizes
  std::map<std::string, std::set<std::size_t>> surface_elements;   // MSH: physical surface → element tags
};

/// Reads a .msh with the Gmsh API (gmsh::open), node tags minus 1 as indices. A face in several
/// physical surfaces (the whole surface and a CAD surface) is read once.
inline ElementFile read_msh(const std::string& path) {
  ElementFile file;
  std::set<std::size_t> faces_read;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(path);
  std::vector<std::size_t> tags;
  std::vector<double> xyz, parametric;
  gmsh::model::mesh::getNodes(tags, xyz, parametric);
  file.nodes.resize(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i)
    file.nodes[tags[i] - 1] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int entity : entities) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> elements, nodes;
      gmsh::model::mesh::getElements(types, elements, nodes, dim, entity);
      for (std::size_t t = 0; t < types.size(); ++t) {
        const std::size_t per = nodes[t].size() / elements[t].size();
        for (std::size_t e = 0; e < elements[t].size(); ++e) {
          std::vector<int> element;
          for (std::size_t k = 0; k < per; ++k) element.push_back(static_cast<int>(nodes[t][per * e + k]) - 1);
          if (dim == 2) {
            file.surface_elements[name].insert(elements[t][e]);
            if (!faces_read.insert(elements[t][e]).second) continue;
            file.faces.push_back(element);
            file.face_types.insert(std::to_string(types[t]));
          } else {
            file.edges[name].push_back({element[0], element[1]});
            file.group_nodes[name].insert(element.begin(), element.end());
          }
        }
      }
    }
  }
  gmsh::finalize();
  for (const auto& [name, elements] : file.surface_elements)
    if (elements.size() == file.faces.size()) file.surface_group = name;
  return file;
}

/// Adds the cells of a VTK file: faces and, by boundary_id and the field data's names, lines.
inline void add_vtk_cells(ElementFile& file, const std::vector<std::vector<int>>& cells, const std::vector<int>& types,
                          const std::vector<int>& ids, const std::map<int, std::string>& names) {
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (types[c] == 3) {
      const std::string& name = names.at(ids[c]);
      file.edges[name].push_back({cells[c][0], cells[c][1]});
      file.group_nodes[name].insert(cells[c].begin(), cells[c].end());
    } else {
      file.faces.push_back(cells[c]);
      file.face_types.insert(std::to_string(types[c]));
      file.surface_group = names.at(ids[c]);
    }
  }
}

/// Reads a legacy VTK file as vtk_legacy_text writes it.
inline ElementFile read_vtk(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line, word;
  for (int i = 0; i < 3; ++i) std::getline(in, line);   // version, title, ASCII
  ElementFile file;
  std::map<int, std::string> names;
  std::vector<std::vector<int>> cells;
  std::vector<int> types, ids;
  int n = 0, size = 0;
  in >> word >> word;   // DATASET UNSTRUCTURED_GRID
  in >> word >> word >> n;
  EXPECT_EQ(word, "FieldData");
  for (int i = 0; i < n; ++i) {
    std::string name, type;
    int tuples = 0, components = 0, id = 0;
    in >> name >> components >> tuples >> type >> id;
    names[id] = name;
  }
  in >> word >> n >> word;
  EXPECT_EQ(word, "double");
  file.nodes.resize(static_cast<std::size_t>(n));
  for (auto& p : file.nodes) in >> p[0] >> p[1] >> p[2];
  in >> word >> n >> size;
  EXPECT_EQ(word, "CELLS");
  cells.resize(static_cast<std::size_t>(n));
  for (auto& cell : cells) {
    int k = 0;
    in >> k;
    cell.resize(static_cast<std::size_t>(k));
    for (int& v : cell) in >> v;
  }
  in >> word >> n;
  types.resize(static_cast<std::size_t>(n));
  for (int& t : types) in >> t;
  // CELL_DATA n SCALARS boundary_id int 1 LOOKUP_TABLE default
  in >> word >> n >> word >> word >> word >> word >> word >> word;
  ids.resize(static_cast<std::size_t>(n));
  for (int& id : ids) in >> id;
  EXPECT_TRUE(in) << path << " ended early";
  add_vtk_cells(file, cells, types, ids, names);
  return file;
}

/// The whitespace-separated numbers of the first <DataArray> after `marker` in XML `text`.
inline std::vector<double> vtu_array(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  const std::size_t begin = text.find('>', at) + 1, end = text.find("</DataArray>", begin);
  std::istringstream in(text.substr(begin, end - begin));
  std::vector<double> values;
  for (double x; in >> x;) values.push_back(x);
  return values;
}

/// Reads a VTK XML UnstructuredGrid as vtu_text writes it.
inline ElementFile read_vtu(const std::string& path) {
  const std::string text = read_text(path);
  ElementFile file;
  std::map<int, std::string> names;
  const std::size_t fieldEnd = text.find("</FieldData>");
  for (std::size_t at = text.find("Name=\""); at < fieldEnd; at = text.find("Name=\"", at + 1)) {
    const std::size_t nameEnd = text.find('"', at + 6);
    const int id = static_cast<int>(vtu_array(text, text.substr(at, nameEnd - at + 1))[0]);
    names[id] = text.substr(at + 6, nameEnd - at - 6);
  }
  const std::vector<double> points = vtu_array(text, "NumberOfComponents=\"3\"");
  for (std::size_t i = 0; i + 2 < points.size(); i += 3)
    file.nodes.push_back({points[i], points[i + 1], points[i + 2]});
  const std::vector<double> connectivity = vtu_array(text, "Name=\"connectivity\""),
                            offsets = vtu_array(text, "Name=\"offsets\""), types = vtu_array(text, "Name=\"types\""),
                            ids = vtu_array(text, "Name=\"boundary_id\"");
  std::vector<std::vector<int>> cells;
  for (std::size_t c = 0; c < offsets.size(); ++c) {
    std::vector<int>& cell = cells.emplace_back();
    for (std::size_t i = c == 0 ? 0 : static_cast<std::size_t>(offsets[c - 1]); i < offsets[c]; ++i)
      cell.push_back(static_cast<int>(connectivity[i]));
  }
  add_vtk_cells(file, cells, std::vector<int>(types.begin(), types.end()), std::vector<int>(ids.begin(), ids.end()),
                names);
  return file;
}

/// Splits an Abaqus data line at commas into trimmed fields.
inline std::vector<std::string> inp_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) {
    const std::size_t a = field.find_first_not_of(' '), b = field.find_last_not_of(' ');
    fields.push_back(a == std::string::npos ? "" : field.substr(a, b - a + 1));
  }
  return fields;
}

/// Reads an Abaqus input as inp_text writes it: *NODE, *ELEMENT, *NSET, *ELSET, *SURFACE.
inline ElementFile read_inp(const std::string& path) {
  std::istringstream in(read_text(path));
  ElementFile file;
  std::string keyword, name;
  std::vector<std::pair<int, int>> surfaceFaces;
  std::map<std::string, std::vector<std::pair<int, int>>> surfaces;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> fields = inp_fields(line);
    if (line.rfind('*', 0) == 0) {
      keyword = fields[0];
      name = fields.size() > 1 ? fields.back().substr(fields.back().find('=') + 1) : "";
      if (keyword == "*ELEMENT") {
        file.face_types.insert(fields[1].substr(5));
        file.surface_group = name;
      }
    } else if (keyword == "*NODE") {
      const double z = fields.size() > 3 ? std::stod(fields[3]) : 0.0;
      file.nodes.push_back({std::stod(fields[1]), std::stod(fields[2]), z});
    } else if (keyword == "*ELEMENT") {
      std::vector<int>& face = file.faces.emplace_back();
      for (std::size_t i = 1; i < fields.size(); ++i) face.push_back(std::stoi(fields[i]) - 1);
    } else if (keyword == "*NSET") {
      for (const std::string& f : fields) file.group_nodes[name].insert(std::stoi(f) - 1);
    } else if (keyword == "*ELSET") {
      file.group_faces[name] += static_cast<int>(fields.size());
    } else if (keyword == "*SURFACE") {
      surfaces[name].emplace_back(std::stoi(fields[0]) - 1, std::stoi(fields[1].substr(1)) - 1);
    }
  }
  for (const auto& [surface, sides] : surfaces)
    for (const auto& [face, side] : sides) {
      const std::vector<int>& nodes = file.faces[static_cast<std::size_t>(face)];
      file.edges[surface.substr(0, surface.size() - 6)].push_back(   // "<loop>_edges"
          {nodes[static_cast<std::size_t>(side)], nodes[(static_cast<std::size_t>(side) + 1) % nodes.size()]});
    }
  return file;
}

/// The undirected edges used by exactly one face of `file`, as (smaller, larger) node pairs.
inline std::set<std::array<int, 2>> boundary_edges_of_faces(const ElementFile& file) {
  std::map<std::array<int, 2>, int> uses;
  for (const std::vector<int>& face : file.faces)
    for (std::size_t i = 0; i < face.size(); ++i) {
      const int a = face[i], b = face[(i + 1) % face.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::set<std::array<int, 2>> boundary;
  for (const auto& [edge, count] : uses)
    if (count == 1) boundary.insert(edge);
  return boundary;
}

/// Expects the groups' edges to be exactly the faces' boundary edges, each in one group, and
/// each group's nodes to be the nodes of its edges (re-derived from the file alone).
inline void expect_groups_cover_boundary(const ElementFile& file) {
  std::set<std::array<int, 2>> grouped;
  for (const auto& [name, edges] : file.edges) {
    std::set<int> nodes;
    for (const auto& [a, b] : edges) {
      EXPECT_TRUE(grouped.insert({std::min(a, b), std::max(a, b)}).second)
          << name << ": edge " << a << "-" << b << " twice";
      nodes.insert({a, b});
    }
    if (file.group_nodes.count(name)) { EXPECT_EQ(file.group_nodes.at(name), nodes) << name; }
  }
  EXPECT_EQ(grouped, boundary_edges_of_faces(file));
}

}  // namespace rq::test
