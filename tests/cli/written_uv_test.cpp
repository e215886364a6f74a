// The uv that `flatten` writes is as exact as the seamless metric (docs/formats.md): read back from
// the OBJ, angle sums are at their targets and every seam is a quarter turn with equal lengths,
// to 1e-10.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli_fixtures.h"
#include "ricciquad/mesh/mesh.h"

namespace rq::test {
namespace {

/// Positions, per-corner uv and faces of the uv OBJ flatten writes (`f v/vt v/vt v/vt`).
struct UvObj {
  int vertices = 0;
  std::vector<Eigen::Vector2d> vt;
  Eigen::MatrixXi F, FT;
};

UvObj read_uv_obj(const std::string& text) {
  UvObj out;
  std::vector<Eigen::Vector3i> f, ft;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "v") ++out.vertices;
    if (kind == "vt") {
      Eigen::Vector2d t;
      words >> t.x() >> t.y();
      out.vt.push_back(t);
    }
    if (kind == "f") {
      Eigen::Vector3i a, b;
      for (int k = 0; k < 3; ++k) {
        std::string corner;
        words >> corner;
        a[k] = std::stoi(corner.substr(0, corner.find('/'))) - 1;
        b[k] = std::stoi(corner.substr(corner.find('/') + 1)) - 1;
      }
      f.push_back(a), ft.push_back(b);
    }
  }
  out.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  out.FT.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) out.F.row(static_cast<Eigen::Index>(i)) = f[i].transpose(), out.FT.row(static_cast<Eigen::Index>(i)) = ft[i].transpose();
  return out;
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

TEST(WrittenUv, GenusThreeMeshSeamsAndAngleSumsAgreeToTenDigits) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"flatten", shared_mesh("3holes.off"), "-o", dir + "/flat.obj", "--report",
                               dir + "/report.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const UvObj obj = read_uv_obj(read_text(dir + "/flat.obj"));
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/report.json"));
  const Mesh mesh(obj.vertices, obj.F);
  auto uv = [&](Halfedge h) {   // uv of the tail of h in its face
    const int f = h.idx / 3, k = h.idx % 3;
    return obj.vt[static_cast<std::size_t>(obj.FT(f, k))];
  };
  double extent = 0;
  for (const Eigen::Vector2d& t : obj.vt) extent = std::max(extent, t.norm());
  std::vector<double> target(static_cast<std::size_t>(obj.vertices));
  for (int v = 0; v < obj.vertices; ++v) target[static_cast<std::size_t>(v)] = mesh.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI;
  for (const auto& c : report["cones"]) target[c["vertex"].get<std::size_t>()] = c["valence"].get<int>() * M_PI / 2;
  std::vector<double> sum(static_cast<std::size_t>(obj.vertices), 0);
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const Halfedge h{c};
    const Eigen::Vector2d e1 = uv(mesh.next(h)) - uv(h), e2 = uv(mesh.prev(h)) - uv(h);
    sum[static_cast<std::size_t>(mesh.tail(h).idx)] += std::atan2(cross(e1, e2), e1.dot(e2));
  }
  double angle_error = 0, rotation_error = 0, length_error = 0;
  for (int v = 0; v < obj.vertices; ++v)
    angle_error = std::max(angle_error, std::abs(sum[static_cast<std::size_t>(v)] - target[static_cast<std::size_t>(v)]));
  int seams = 0;
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const Halfedge h{c}, t = mesh.twin(h);
    if (mesh.isBoundary(t) || t.idx < h.idx) continue;
    const Eigen::Vector2d a = uv(mesh.next(h)) - uv(h), b = uv(t) - uv(mesh.next(t));   // the edge, tail → head, on both sides
    const double rotation = std::atan2(cross(a, b), a.dot(b));
    const double quarter = std::round(rotation / (M_PI / 2)) * (M_PI / 2);
    rotation_error = std::max(rotation_error, std::abs(rotation - quarter));
    length_error = std::max(length_error, std::abs(a.norm() - b.norm()) / extent);
    seams += quarter != 0 || (a - b).norm() > 1e-10 * extent;
  }
  std::printf("written uv: angle sums %.2g, seam rotations %.2g, seam lengths %.2g (of the uv extent)\n",
              angle_error, rotation_error, length_error);
  EXPECT_LT(angle_error, 1e-10);
  EXPECT_LT(rotation_error, 1e-10);
  EXPECT_LT(length_error, 1e-10);
  EXPECT_GT(seams, 0);   // a genus-3 surface is cut: some edges do change charts
}

}  // namespace
}  // namespace rq::test
