// The triangle size of a CAD model from the quad size asked for (docs/cli.md, "CAD input").
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/io/number_text.h"
#include "ricciquad/io/read_cad.h"

namespace rq {
namespace {

/// Equilateral triangles of edge h over `area`.
double triangles_for(double area, double h) { return area / (std::sqrt(3.0) / 4 * h * h); }

/// Edge of `count` equilateral triangles over `area`.
double edge_for(double area, double count) { return std::sqrt(4 * area / (std::sqrt(3.0) * count)); }

std::string text(double x) {
  std::string out;
  append_real(out, x, 6);
  return out;
}

}  // namespace

double cad_triangle_size(double area, const CadMeshSize& size) {
  if (!(area > 0) || !std::isfinite(area))
    throw InputError("CAD model: its surfaces have no area (" + text(area) + "), nothing to mesh");
  if (size.quad_size < 0 || size.quad_faces < 0 || !std::isfinite(size.quad_size))
    throw InputError("CAD model: the quad size and face count must be positive");
  if (size.quad_size > 0 && size.quad_faces > 0) throw InputError("CAD model: give a quad size or a face count, not both");
  double h = edge_for(area, kDefaultCadTriangles);
  if (size.quad_size > 0) h = std::min(h, size.quad_size / kCadTrianglesPerQuadEdge);
  if (size.quad_faces > 0) h = std::min(h, std::sqrt(area / size.quad_faces) / kCadTrianglesPerQuadEdge);
  if (triangles_for(area, h) > kMaxCadTriangles)
    throw InputError("CAD model: the quad size asks for triangles of edge " + text(h) + ", about " +
                     std::to_string(static_cast<long long>(triangles_for(area, h))) + " of them over the model's area " +
                     text(area) + ", more than " + std::to_string(static_cast<long long>(kMaxCadTriangles)) +
                     ": use a larger --size or a smaller --faces");
  return h;
}

}  // namespace rq
