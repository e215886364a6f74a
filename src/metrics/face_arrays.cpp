// Checks and conversions of the face arrays the metrics read.
#include "ricciquad/metrics/face_arrays.h"

#include <Eigen/Geometry>

#include "ricciquad/core/error.h"

namespace rq {

void check_face_arrays(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int corners, const std::string& what) {
  if (V.cols() != 3)
    throw InputError(what + ": vertex array has " + std::to_string(V.cols()) + " columns; pass #V×3 positions");
  const bool columnsOk = corners == 0 ? (F.cols() == 3 || F.cols() == 4) : F.cols() == corners;
  if (!columnsOk)
    throw InputError(what + ": face array has " + std::to_string(F.cols()) + " columns; pass #F×" +
                     (corners == 0 ? std::string("3 triangles or #F×4 quads") : std::to_string(corners)));
  if (F.rows() == 0) throw InputError(what + ": the mesh has no faces; pass at least one face");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (Eigen::Index k = 0; k < F.cols(); ++k) {
      const int v = F(f, k);
      if (v < 0 || v >= V.rows())
        throw InputError(what + ": face " + std::to_string(f) + " references vertex " + std::to_string(v) +
                         " but there are " + std::to_string(V.rows()) + " vertices; fix the face indices");
      if (!V.row(v).allFinite())
        throw InputError(what + ": vertex " + std::to_string(v) + " (used by face " + std::to_string(f) +
                         ") has a non-finite coordinate; fix its position");
    }
}

Eigen::MatrixXi triangles_of_faces(const Eigen::MatrixXi& F) {
  if (F.cols() == 3) return F;
  Eigen::MatrixXi T(2 * F.rows(), 3);
  for (Eigen::Index q = 0; q < F.rows(); ++q) {
    T.row(2 * q) << F(q, 0), F(q, 1), F(q, 2);
    T.row(2 * q + 1) << F(q, 0), F(q, 2), F(q, 3);
  }
  return T;
}

double referenced_bbox_diagonal(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  if (F.size() == 0) return 0.0;
  Eigen::Vector3d lo = V.row(F(0, 0)).transpose(), hi = lo;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (Eigen::Index k = 0; k < F.cols(); ++k) {
      lo = lo.cwiseMin(V.row(F(f, k)).transpose());
      hi = hi.cwiseMax(V.row(F(f, k)).transpose());
    }
  return (hi - lo).norm();
}

double surface_area(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  double area = 0;
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)).transpose(), b = V.row(F(f, 1)).transpose(), c = V.row(F(f, 2)).transpose();
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

}  // namespace rq
