// Cross-field sites on an even grid, and crosses drawn along the face directions.
#include "ricciquad/render/planar_cross_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "picture_checks.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/render/planar_style.h"

namespace rq::test {
namespace {

Scene grid_scene_with_direction(const Eigen::Vector3d& direction) {
  const TriangleArrays grid = grid_rectangle(6, 4, 3, 2);
  Scene scene;
  scene.V = grid.V;
  scene.F = grid.F;
  scene.cross_field = direction.transpose().replicate(grid.F.rows(), 1);
  return scene;
}

// Property: one site per cell, at the cell's centre, inside the face it names, and every cell
// whose centre lies well inside the surface has one.
TEST(CrossFieldSites, OnePerCellCentreInsideTheSurface) {
  const Scene scene = grid_scene_with_direction(Eigen::Vector3d(1, 0, 0));
  const PlanarFrame frame = planar_frame(scene, 640);
  const double cell = frame.size(kCrossSpacing);
  const std::vector<CrossSite> sites = cross_field_sites(frame, scene);
  std::set<std::pair<long long, long long>> cells;
  for (const CrossSite& site : sites) {
    const Eigen::Vector2d c = site.centre / cell;
    EXPECT_NEAR(c.x() - std::floor(c.x()), 0.5, 1e-9);
    EXPECT_NEAR(c.y() - std::floor(c.y()), 0.5, 1e-9);
    EXPECT_TRUE(cells.insert({static_cast<long long>(c.x()), static_cast<long long>(c.y())}).second) << "two sites";
    ASSERT_GE(site.face, 0);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) centroid += scene.V.row(scene.F(site.face, k)).transpose() / 3;
    EXPECT_LT((frame.to_picture(centroid) - site.centre).norm(), frame.scale * 0.5 * std::sqrt(2.0) + 1e-9)
        << "a site lies in its face, so within a face diameter of its centroid";
  }
  int expected = 0;
  const Eigen::Vector2d lo = at(frame, 0, 2), hi = at(frame, 3, 0);   // picture box of the surface
  for (long long row = 0; (row + 0.5) * cell < frame.height; ++row)
    for (long long column = 0; (column + 0.5) * cell < frame.width; ++column) {
      const Eigen::Vector2d centre = cell * Eigen::Vector2d(column + 0.5, row + 0.5);
      const bool inside = (centre.array() > lo.array() + 1e-6).all() && (centre.array() < hi.array() - 1e-6).all();
      expected += inside;
      if (inside) { EXPECT_TRUE(cells.count({column, row})) << "cell " << column << ", " << row << " has no cross"; }
    }
  EXPECT_EQ(static_cast<int>(sites.size()), expected);
}

TEST(CrossFieldSites, FacesWithoutDirectionCarryNone) {
  Scene scene = grid_scene_with_direction(Eigen::Vector3d::Zero());
  EXPECT_TRUE(cross_field_sites(planar_frame(scene, 640), scene).empty());
}

TEST(DrawCrossField, ArmsFollowTheDirectionAndItsQuarterTurn) {
  const double s = std::sqrt(0.5);
  const Scene scene = grid_scene_with_direction(Eigen::Vector3d(s, s, 0));   // 45°: a diagonal cross
  const PlanarFrame frame = planar_frame(scene, 1500);
  const Image image = render(frame, [&](cairo_t* cr) { draw_cross_field(cr, frame, scene); });
  const double arm = 0.3 * frame.size(kCrossSpacing);
  int checked = 0;
  for (const CrossSite& site : cross_field_sites(frame, scene)) {
    const Eigen::Vector2d along = 0.6 * arm * Eigen::Vector2d(s, -s);   // y down in the picture
    const Eigen::Vector2d across(-along.y(), along.x());
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(site.centre + along), Eigen::Vector2d(site.centre - along),
                                     Eigen::Vector2d(site.centre + across)})
      EXPECT_GT(coverage(image.pixel_at(p), kCrossFieldColour), 0.25);
    EXPECT_TRUE(same(image.pixel_at(site.centre + Eigen::Vector2d(0.6 * arm, 0)), kBackgroundColour))
        << "no axis-aligned arm";
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace rq::test
