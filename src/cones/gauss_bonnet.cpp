// Gauss–Bonnet check for quad-mesh cone metrics, in units of π/2 (the paper's §3, docs/design.md §4).
#include <string>
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/error.h"

namespace rq {
namespace {

std::string join_options(const std::vector<std::string>& options) {
  std::string s;
  for (std::size_t i = 0; i < options.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == options.size() ? ", or " : ", ")) + options[i];
  return s;
}

std::string of_valence(int count, int valence) {
  return (count == 1 ? std::string("one") : std::to_string(count)) + " of valence " + std::to_string(valence);
}

/// How to change the cones so their total moves by `missing` units of π/2 (missing ≠ 0).
std::string suggested_fix(int missing, bool has_boundary, bool has_convex_corners) {
  std::vector<std::string> examples;
  if (missing < 0) {
    const int excess = -missing;
    int previous = 0;
    for (int count : {1, 2, 4, excess})
      if (count > previous && excess % count == 0) {
        examples.push_back(of_valence(count, 4 + excess / count));
        previous = count;
      }
    std::string fix = "add interior cones whose valences exceed 4 by " + std::to_string(excess) + " in total (e.g. " +
                      join_options(examples) + "), or raise the valences of existing cones by " +
                      std::to_string(excess) + " in total";
    if (has_convex_corners)
      fix += ", or remove boundary corners of valence 1 (each contributes +1; \"corners\": \"none\" makes every boundary "
             "vertex straight)";
    if (has_boundary) fix += ", or add boundary corners of valence 3 (270°, each contributes −1)";
    return fix;
  }
  for (int valence : {3, 2, 1})
    if (missing % (4 - valence) == 0) examples.push_back(of_valence(missing / (4 - valence), valence));
  std::string fix = "add interior cones whose valences fall short of 4 by " + std::to_string(missing) +
                    " in total (e.g. " + join_options(examples) + "), or lower the valences of existing cones by " +
                    std::to_string(missing) + " in total";
  if (has_boundary) fix += ", or add boundary corners of valence 1 (90°, each contributes +1)";
  return fix;
}

}  // namespace

GaussBonnet gauss_bonnet(const Mesh& mesh, const ConeSet& cones) {
  GaussBonnet gb;
  for (int v = 0; v < mesh.nVertices(); ++v)
    gb.prescribed += (mesh.isBoundary(Vertex{v}) ? 2 : 4) - cones.valence[v];
  gb.required = 4 * (mesh.nVertices() - mesh.nEdges() + mesh.nFaces());
  return gb;
}

void require_gauss_bonnet(const Mesh& mesh, const ConeSet& cones) {
  const GaussBonnet gb = gauss_bonnet(mesh, cones);
  if (gb.ok()) return;
  int interior = 0, corners = 0;
  bool convex_corners = false;
  for (const Cone& c : cones.cones) {
    (c.boundary ? corners : interior) += 1;
    convex_corners = convex_corners || (c.boundary && c.valence == 1);
  }
  const int chi = gb.required / 4;
  throw InputError("cone spec: Gauss–Bonnet fails: the " + std::to_string(interior) + " interior cone(s) and " +
                   std::to_string(corners) + " boundary corner(s) prescribe total curvature " +
                   std::to_string(gb.prescribed) + " (units of π/2: Σ(4−k) inside + Σ(2−k) on the boundary) but χ = " +
                   std::to_string(chi) + " requires 4χ = " + std::to_string(gb.required) + ": " +
                   suggested_fix(gb.required - gb.prescribed, !mesh.boundaryLoops().empty(), convex_corners));
}

}  // namespace rq
