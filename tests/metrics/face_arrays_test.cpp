#include "ricciquad/metrics/face_arrays.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <limits>

#include "quad_fixtures.h"
#include "ricciquad/metrics/quad_generators.h"
#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(FaceArrays, QuadsSplitIntoTwoTrianglesCoveringTheirArea) {
  const QuadArrays m = quad_grid(3, 2, 3.0, 2.0);
  const Eigen::MatrixXi T = triangles_of_faces(m.Q);
  ASSERT_EQ(T.rows(), 2 * m.Q.rows());
  double area = 0;
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Eigen::Vector3d a = m.V.row(T(t, 0)), b = m.V.row(T(t, 1)), c = m.V.row(T(t, 2));
    const double z = (b - a).cross(c - a).z();
    EXPECT_GT(z, 0.0);   // orientation kept
    area += 0.5 * z;
  }
  EXPECT_DOUBLE_EQ(area, 6.0);
  EXPECT_EQ(T.row(2 * 4), Eigen::RowVector3i(m.Q(4, 0), m.Q(4, 1), m.Q(4, 2)));
  EXPECT_EQ(T.row(2 * 4 + 1), Eigen::RowVector3i(m.Q(4, 0), m.Q(4, 2), m.Q(4, 3)));
  const Eigen::MatrixXi same = triangles_of_faces(T);
  EXPECT_EQ(same, T);
}

TEST(FaceArrays, DiagonalIgnoresUnreferencedVertices) {
  QuadArrays m = quad_grid(1, 1, 3.0, 4.0);
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 100, 100, 100;
  EXPECT_DOUBLE_EQ(referenced_bbox_diagonal(m.V, m.Q), 5.0);
}

TEST(FaceArrays, ChecksNameTheProblem) {
  const QuadArrays m = quad_grid(2, 2);
  EXPECT_NO_THROW(check_face_arrays(m.V, m.Q, 4, "t"));
  EXPECT_NO_THROW(check_face_arrays(m.V, m.Q, 0, "t"));
  EXPECT_THROW(check_face_arrays(m.V, m.Q, 3, "t"), InputError);
  EXPECT_THROW(check_face_arrays(m.V, Eigen::MatrixXi(0, 4), 4, "t"), InputError);
  Eigen::MatrixXi five(1, 5);
  five << 0, 1, 2, 3, 4;
  EXPECT_THROW(check_face_arrays(m.V, five, 0, "t"), InputError);
  Eigen::MatrixXd inf = m.V;
  inf(8, 2) = std::numeric_limits<double>::infinity();
  try {
    check_face_arrays(inf, m.Q, 4, "mesh A");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 8"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mesh A"), std::string::npos) << e.what();
  }
  // A non-finite vertex no face uses is not an error.
  Eigen::MatrixXd extra(m.V.rows() + 1, 3);
  extra << m.V, Eigen::RowVector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NO_THROW(check_face_arrays(extra, m.Q, 4, "t"));
  Eigen::MatrixXi out = m.Q;
  out(3, 1) = 9;
  try {
    check_face_arrays(m.V, out, 4, "t");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rq
