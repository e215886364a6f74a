// What a mesh file holds before validation: positions and polygon faces.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ricciquad/core/diagnostics.h"

namespace rq {

/// Raw file contents: #V×3 positions and faces as vertex-index lists (0-based, unchecked).
struct PolygonSoup {
  Eigen::MatrixXd V;
  std::vector<std::vector<int>> faces;
  bool from_stl = false;   // STL stores each triangle's corners separately: weld before use
  Warnings warnings;
};

}  // namespace rq
