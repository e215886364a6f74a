// Synthetic seamless maps for the trace tests: planar rectilinear domains with uv = xy,
// "k squares around a cone" disks, and the flat cube; optionally jittered or rotated.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <vector>

#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/layout/layout.h"
#include "ricciquad/layout/seamless_map.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq::test {

/// A mesh with a seamless map, its cut and the valences the map realises.
struct SeamlessCase {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  Mesh mesh;
  Layout uv;
  CutGraph cut;
  VertexData<int> valence;
};

/// Cut edges = edges whose two sides carry different uv; valence = uv angle / (π/2), rounded.
inline void finish_case(SeamlessCase& c) {
  c.mesh = Mesh(static_cast<int>(c.V.rows()), c.F);
  const Mesh& m = c.mesh;
  c.cut.is_cut = EdgeData<char>(static_cast<std::size_t>(m.nEdges()), 0);
  for (int e = 0; e < m.nEdges(); ++e) {
    const Halfedge h = m.halfedge(Edge{e}), t = m.twin(h);
    if (m.isBoundary(t)) continue;
    const bool same = c.uv.uv[h.idx] == c.uv.uv[m.next(t).idx] && c.uv.uv[m.next(h).idx] == c.uv.uv[t.idx];
    c.cut.is_cut[e] = same ? 0 : 1;
  }
  c.valence = VertexData<int>(static_cast<std::size_t>(m.nVertices()), 4);
  for (int v = 0; v < m.nVertices(); ++v)
    c.valence[v] = static_cast<int>(std::lround(vertex_fan(m, c.uv.uv, Vertex{v}).total / (M_PI / 2)));
}

/// The seamless map of `c` (seamless_map), its transitions measured on `c.uv` with the cut
/// segments split at the vertices whose valence is not the regular one.
inline SeamlessMap map_of(const SeamlessCase& c) {
  VertexData<char> singular(static_cast<std::size_t>(c.mesh.nVertices()), 0);
  for (int v = 0; v < c.mesh.nVertices() && v < static_cast<int>(c.valence.size()); ++v)
    singular[v] = c.valence[v] != (c.mesh.isBoundary(Vertex{v}) ? 2 : 4);
  return seamless_map(c.mesh, c.cut, c.uv, singular);
}

/// A planar domain made of the unit cells (i, j), 0 ≤ i < W, 0 ≤ j < H, with keep(i, j),
/// each split into n×n squares and two triangles per square; uv = xy. `jitter` (≤ 0.25) moves
/// every interior lattice vertex randomly by up to jitter/n in x and y.
inline SeamlessCase cell_domain(int W, int H, int n, const std::function<bool(int, int)>& keep, double jitter = 0,
                                unsigned seed = 1) {
  SeamlessCase c;
  const int NX = W * n, NY = H * n;
  auto cell_kept = [&](int x, int y) {   // small square (x, y)
    if (x < 0 || y < 0 || x >= NX || y >= NY) return false;
    return keep(x / n, y / n);
  };
  std::map<int, int> index;
  std::vector<Eigen::Vector3d> pts;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto vertex = [&](int x, int y) {
    const int key = y * (NX + 1) + x;
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const bool interior = cell_kept(x, y) && cell_kept(x - 1, y) && cell_kept(x, y - 1) && cell_kept(x - 1, y - 1);
    Eigen::Vector3d p(double(x) / n, double(y) / n, 0);
    if (interior && jitter > 0) p += Eigen::Vector3d(u(rng), u(rng), 0) * (jitter / n);
    pts.push_back(p);
    return index[key] = static_cast<int>(pts.size()) - 1;
  };
  std::vector<Eigen::Vector3i> tris;
  for (int y = 0; y < NY; ++y)
    for (int x = 0; x < NX; ++x) {
      if (!cell_kept(x, y)) continue;
      const int a = vertex(x, y), b = vertex(x + 1, y), d = vertex(x + 1, y + 1), e = vertex(x, y + 1);
      if ((x + y) % 2 == 0) tris.push_back({a, b, d}), tris.push_back({a, d, e});
      else tris.push_back({a, b, e}), tris.push_back({b, d, e});
    }
  c.V.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) c.V.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  c.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) c.F.row(static_cast<Eigen::Index>(i)) = tris[i].transpose();
  Mesh m(static_cast<int>(c.V.rows()), c.F);
  c.uv.uv = CornerData<Eigen::Vector2d>(static_cast<std::size_t>(m.nCorners()), Eigen::Vector2d::Zero());
  for (int f = 0; f < m.nFaces(); ++f)
    for (int k = 0; k < 3; ++k) c.uv.uv[3 * f + k] = c.V.row(c.F(f, k)).head<2>().transpose();
  finish_case(c);
  return c;
}

/// A planar triangulation (V #V×3 with z = 0, F counter-clockwise) with uv = xy.
inline SeamlessCase planar_map(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  SeamlessCase c;
  c.V = V;
  c.F = F;
  c.uv.uv = CornerData<Eigen::Vector2d>(static_cast<std::size_t>(3 * F.rows()), Eigen::Vector2d::Zero());
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) c.uv.uv[3 * f + k] = V.row(F(f, k)).head<2>().transpose();
  finish_case(c);
  return c;
}

/// k unit squares glued around a centre vertex into a disk (the centre is a cone of valence k),
/// each an n×n grid; square i's uv is its local frame turned by i·π/2 (so the only cut is the
/// spoke between the last and the first square), then the whole map is turned by `frame`
/// radians. `jitter` moves square-interior vertices by up to jitter/n.
inline SeamlessCase cone_disk(int k, int n, double frame = 0, double jitter = 0, unsigned seed = 1) {
  SeamlessCase c;
  std::vector<Eigen::Vector3d> pts{Eigen::Vector3d::Zero()};
  std::vector<int> spoke(static_cast<std::size_t>(k * (n + 1)), 0);   // spoke i, position t (t = 0 is the centre)
  const double sector = 2 * M_PI / k;
  auto dir = [&](int i) { return Eigen::Vector3d(std::cos(i * sector), std::sin(i * sector), 0); };
  for (int i = 0; i < k; ++i)
    for (int t = 1; t <= n; ++t) {
      pts.push_back(dir(i) * double(t) / n);
      spoke[static_cast<std::size_t>(i * (n + 1) + t)] = static_cast<int>(pts.size()) - 1;
    }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::vector<int>> own(static_cast<std::size_t>(k));
  std::vector<Eigen::Vector2d> local{Eigen::Vector2d::Zero()};   // per vertex: local coords in *one* square
  local.resize(pts.size());
  for (int i = 0; i < k; ++i)
    for (int t = 1; t <= n; ++t) local[static_cast<std::size_t>(spoke[static_cast<std::size_t>(i * (n + 1) + t)])] = {double(t) / n, 0};
  auto id = [&](int i, int a, int b) -> int {   // square i, lattice point (a, b)
    if (b == 0) return spoke[static_cast<std::size_t>(i * (n + 1) + a)];
    if (a == 0) return spoke[static_cast<std::size_t>(((i + 1) % k) * (n + 1) + b)];
    return own[static_cast<std::size_t>(i)][static_cast<std::size_t>((b - 1) * n + (a - 1))];
  };
  std::vector<std::vector<Eigen::Vector2d>> square_local(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i)
    for (int b = 1; b <= n; ++b)
      for (int a = 1; a <= n; ++a) {
        Eigen::Vector2d p(double(a) / n, double(b) / n);
        if (a < n && b < n && jitter > 0) p += Eigen::Vector2d(u(rng), u(rng)) * (jitter / n);
        pts.push_back(p.x() * dir(i) + p.y() * dir(i + 1));
        own[static_cast<std::size_t>(i)].push_back(static_cast<int>(pts.size()) - 1);
        square_local[static_cast<std::size_t>(i)].push_back(p);
      }
  auto local_of = [&](int i, int a, int b) -> Eigen::Vector2d {
    if (a == 0 || b == 0) return {double(a) / n, double(b) / n};
    return square_local[static_cast<std::size_t>(i)][static_cast<std::size_t>((b - 1) * n + (a - 1))];
  };
  std::vector<Eigen::Vector3i> tris;
  std::vector<Eigen::Vector2d> corner_uv;
  const Eigen::Rotation2Dd turn_frame(frame);
  for (int i = 0; i < k; ++i) {
    auto turn = [i](Eigen::Vector2d p) {   // i exact quarter turns
      for (int r = 0; r < i % 4; ++r) p = Eigen::Vector2d(-p.y(), p.x());
      return p;
    };
    auto emit = [&](std::array<int, 2> p, std::array<int, 2> q, std::array<int, 2> r) {
      tris.push_back({id(i, p[0], p[1]), id(i, q[0], q[1]), id(i, r[0], r[1])});
      for (const auto& s : {p, q, r}) corner_uv.push_back(turn_frame * turn(local_of(i, s[0], s[1])));
    };
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        if ((a + b) % 2 == 0) emit({a, b}, {a + 1, b}, {a + 1, b + 1}), emit({a, b}, {a + 1, b + 1}, {a, b + 1});
        else emit({a, b}, {a + 1, b}, {a, b + 1}), emit({a + 1, b}, {a + 1, b + 1}, {a, b + 1});
      }
  }
  c.V.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) c.V.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  c.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) c.F.row(static_cast<Eigen::Index>(i)) = tris[i].transpose();
  c.uv.uv = CornerData<Eigen::Vector2d>(corner_uv.size(), Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < corner_uv.size(); ++i) c.uv.uv[static_cast<int>(i)] = corner_uv[i];
  finish_case(c);
  return c;
}

/// The surface of the cube [−1,1]³ (n×n squares per side) with each side's own planar frame
/// as its uv, turned by `frame` radians: every cube edge is a cut, every cube corner a cone of
/// valence 3; with frame ≠ 0 the prongs cross the sides obliquely. `jitter` (≤ 0.25) moves the
/// vertices inside the sides within their side by up to jitter·(2/n).
inline SeamlessCase flat_cube(int n, double frame = 0, double jitter = 0, unsigned seed = 1) {
  SeamlessCase c;
  const TriangleArrays cube = cube_surface(n, false);
  c.V = cube.V;
  c.F = cube.F;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int v = 0; v < c.V.rows() && jitter > 0; ++v) {
    int on_side = 0;
    for (int k = 0; k < 3; ++k) on_side += std::fabs(c.V(v, k)) == 1.0;
    if (on_side != 1) continue;   // on a cube edge or corner: stays
    for (int k = 0; k < 3; ++k)
      if (std::fabs(c.V(v, k)) != 1.0) c.V(v, k) += u(rng) * jitter * 2.0 / n;
  }
  c.uv.uv = CornerData<Eigen::Vector2d>(static_cast<std::size_t>(3 * c.F.rows()), Eigen::Vector2d::Zero());
  for (int f = 0; f < c.F.rows(); ++f) {
    const Eigen::Vector3d centroid = (c.V.row(c.F(f, 0)) + c.V.row(c.F(f, 1)) + c.V.row(c.F(f, 2))).transpose() / 3;
    int axis = 0;
    centroid.cwiseAbs().maxCoeff(&axis);
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    normal[axis] = centroid[axis] > 0 ? 1 : -1;
    const Eigen::Vector3d t1 = Eigen::Vector3d::Unit((axis + 1) % 3), t2 = normal.cross(t1);
    const Eigen::Vector2d offset(4.0 * axis, normal[axis] > 0 ? 0.0 : 4.0);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = c.V.row(c.F(f, k)).transpose();
      c.uv.uv[3 * f + k] = Eigen::Rotation2Dd(frame) * Eigen::Vector2d(p.dot(t1), p.dot(t2)) + offset;
    }
  }
  finish_case(c);
  return c;
}

/// The torus of revolution (n×m quads) with the flat unwrapped grid as uv: no cone at all,
/// the two seams are cuts with pure translations.
inline SeamlessCase flat_torus(int n, int m) {
  SeamlessCase c;
  const TriangleArrays t = torus(n, m, 2.0, 0.7);
  c.V = t.V;
  c.F = t.F;
  c.uv.uv = CornerData<Eigen::Vector2d>(static_cast<std::size_t>(3 * c.F.rows()), Eigen::Vector2d::Zero());
  int f = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {   // the generator's quad (i, j): faces (a, b, d) and (a, d, c)
      const Eigen::Vector2d a(i, j), b(i + 1, j), cc(i, j + 1), d(i + 1, j + 1);
      c.uv.uv[3 * f] = a, c.uv.uv[3 * f + 1] = b, c.uv.uv[3 * f + 2] = d, ++f;
      c.uv.uv[3 * f] = a, c.uv.uv[3 * f + 1] = d, c.uv.uv[3 * f + 2] = cc, ++f;
    }
  finish_case(c);
  return c;
}

}  // namespace rq::test
