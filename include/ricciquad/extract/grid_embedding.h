// The integer grid of one patch placed in its flat rectangle (docs/design.md §10): a Tutte
// embedding, so every quad of the grid is convex whatever the border points are.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rq {

/// The border of an a×b grid on the rectangle [0, width]×[0, height]: the x of the a+1 points
/// on the bottom and top sides (left to right) and the y of the b+1 points on the left and
/// right sides (bottom to top), each sequence strictly increasing from 0 to the side's length.
struct GridBorder {
  double width = 0, height = 0;
  std::vector<double> bottom_x, top_x, left_y, right_y;
};

/// Positions of the (a+1)×(b+1) grid points, row-major (point (i, j) at row j·(a+1) + i): the
/// border points on the sides, every interior point the weighted mean of its four neighbours
/// (weight (a/width)² along rows, (b/height)² along columns, so an evenly spaced border gives
/// the evenly spaced grid exactly). That is Tutte's barycentric embedding (Tutte 1963) with
/// positive weights and the border on a convex polygon, whose faces are convex (Floater 2003;
/// Gortler, Gotsman, Thurston 2006): no quad folds, unlike a transfinite (Coons) blend of
/// sides parametrized at different rates. Throws InputError for a border that is not strictly
/// increasing from 0 to the side lengths or sizes that do not match; std::logic_error (a bug)
/// when round-off leaves a quad not positively oriented.
Eigen::MatrixX2d embed_grid(const GridBorder& border);

}  // namespace rq
