// Stand-in for rq::read_mesh (branch io) in the mesh tests until it is merged: plain OFF and
// OBJ (v / f lines, f v/vt/vn) only, no error handling beyond what the shared meshes need.
#pragma once
#include <fstream>
#include <sstream>
#include <string>

#include "ricciquad/io/polygon_soup.h"

namespace rq::test {

inline PolygonSoup read_local_mesh(const std::string& path) {
  std::ifstream in(path);
  PolygonSoup soup;
  std::vector<Eigen::Vector3d> points;
  auto finish = [&] {
    soup.V.resize(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t i = 0; i < points.size(); ++i) soup.V.row(static_cast<Eigen::Index>(i)) = points[i];
    return soup;
  };
  if (path.size() > 4 && path.substr(path.size() - 4) == ".off") {
    std::string header;
    int nv = 0, nf = 0, ne = 0;
    in >> header >> nv >> nf >> ne;
    points.resize(static_cast<std::size_t>(nv));
    for (auto& p : points) in >> p[0] >> p[1] >> p[2];
    for (int f = 0; f < nf; ++f) {
      int n = 0;
      in >> n;
      std::vector<int> face(static_cast<std::size_t>(n));
      for (int& v : face) in >> v;
      soup.faces.push_back(face);
      std::string rest;
      std::getline(in, rest);   // optional colour
    }
    return finish();
  }
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      ls >> p[0] >> p[1] >> p[2];
      points.push_back(p);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string corner;
      while (ls >> corner) face.push_back(std::stoi(corner.substr(0, corner.find('/'))) - 1);
      soup.faces.push_back(face);
    }
  }
  return finish();
}

}  // namespace rq::test
