// Shared-mesh loading for the metrics tests.
#pragma once
#include <Eigen/Core>
#include <string>

#include "ricciquad/io/read_mesh.h"

namespace rq::test {

/// The triangle mesh in a shared mesh file as #V×3 / #F×3 arrays; false (arrays untouched)
/// when some face is not a triangle.
inline bool read_triangles(const std::string& path, Eigen::MatrixXd& V, Eigen::MatrixXi& F) {
  const PolygonSoup soup = read_mesh(path);
  for (const auto& face : soup.faces)
    if (face.size() != 3) return false;
  V = soup.V;
  F.resize(static_cast<Eigen::Index>(soup.faces.size()), 3);
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) F(static_cast<Eigen::Index>(f), k) = soup.faces[f][static_cast<std::size_t>(k)];
  return true;
}

}  // namespace rq::test
