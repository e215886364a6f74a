// The integer grid of one patch placed in its flat rectangle (docs/design.md §10): a Coons blend
// of its sides, or a Tutte embedding where that folds, so every quad is convex whatever the border.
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

/// Positions of the (a+1)×(b+1) grid points, row-major (point (i, j) at row j·(a+1) + i), the
/// border points on the sides. Inside, the transfinite (Coons) blend of the sides — x between
/// the bottom and top points of the column, y between the left and right points of the row,
/// which carries each side's spacing across — when all its quads are convex; it folds when both
/// pairs of opposite sides are parametrized at different rates (its Jacobian is
/// x_ξ·y_η − (top − bottom)(right − left)), and then every interior point is the weighted mean of
/// its four neighbours (weight (a/width)² along rows, (b/height)² along columns; an evenly spaced
/// border gives the evenly spaced grid exactly): Tutte's barycentric embedding (Tutte 1963) with
/// positive weights and the border on a convex polygon, whose faces are convex (Floater 2003;
/// Gortler, Gotsman, Thurston 2006). Either way no quad folds. Throws InputError for a border
/// that is not strictly increasing from 0 to the side lengths or sizes that do not match;
/// std::logic_error (a bug) when round-off leaves a Tutte quad not convex.
Eigen::MatrixX2d embed_grid(const GridBorder& border);

}  // namespace rq
