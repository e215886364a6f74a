// Procedural quad meshes: a planar rectangle grid and a torus of revolution.
#include "ricciquad/metrics/quad_generators.h"

#include <cmath>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {

namespace {

constexpr double kPi = 3.14159265358979323846;

void check_counts(int a, int b, int least, const char* what) {
  if (a < least || b < least)
    throw InputError(std::string(what) + ": needs at least " + std::to_string(least) + " quads along each side, got " +
                     std::to_string(a) + "×" + std::to_string(b));
}

}  // namespace

QuadArrays quad_grid(int nx, int ny, double width, double height) {
  check_counts(nx, ny, 1, "quad grid");
  QuadArrays m;
  m.V.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.V.row(j * (nx + 1) + i) << width * i / nx, height * j / ny, 0.0;
  m.Q.resize(nx * ny, 4);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v = j * (nx + 1) + i;
      m.Q.row(j * nx + i) << v, v + 1, v + nx + 2, v + nx + 1;
    }
  return m;
}

QuadArrays quad_torus(int n_major, int n_minor, double R, double r) {
  check_counts(n_major, n_minor, 3, "quad torus");
  QuadArrays m;
  m.V.resize(n_major * n_minor, 3);
  m.Q.resize(n_major * n_minor, 4);
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const double u = 2 * kPi * i / n_major, v = 2 * kPi * j / n_minor;
      m.V.row(i * n_minor + j) << (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v);
      const int i1 = (i + 1) % n_major, j1 = (j + 1) % n_minor;
      m.Q.row(i * n_minor + j) << i * n_minor + j, i1 * n_minor + j, i1 * n_minor + j1, i * n_minor + j1;
    }
  return m;
}

}  // namespace rq
