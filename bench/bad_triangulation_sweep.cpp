// How the pipeline copes with valid but ugly triangulations (docs/design.md §13, bench/RESULTS.md):
// needle fans, high-valence poles, CAD-like cylinders (tests/support/bad_triangulations.h), written
// as binary STL and read back like a CAD export, and every shared mesh (but the non-manifold cow)
// with random non-Delaunay flips; each with farthest-point cones and with automatic cones. Per case
// it prints the triangulation's worst aspect ratio and valence, whether `flatten` needed
// refinement (vertices it inserted where the metric degenerated), its angle error, and what `quad`
// gave. The goal (intrinsic Delaunay flips, not built yet) is no refinement and a valid quad mesh
// everywhere; this sweep measures how far the fixed-triangulation flow is from it.
//
// Usage: build/bench/bad_triangulation_sweep [--only NAME] [--faces N (default 2000)]
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bad_triangulations.h"
#include "cone_sets.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"
#include "test_support.h"

namespace {

struct Case {
  std::string name;
  rq::TriangleArrays mesh;
};

struct Tally {
  int cases = 0, flatten_ok = 0, without_refinement = 0, with_flips = 0, quad_valid = 0;
};

/// The mesh as a binary STL file, then read back and welded as any STL input is.
rq::LoadedInput through_stl(const rq::TriangleArrays& mesh, const std::string& folder, const std::string& name) {
  const std::string path = folder + "/" + name + ".stl";
  std::ofstream out(path, std::ios::binary);
  char header[80] = "ricciquad bad_triangulation_sweep";
  out.write(header, 80);
  const auto count = static_cast<std::uint32_t>(mesh.F.rows());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) values[3 + 3 * k + d] = static_cast<float>(mesh.V(mesh.F(f, k), d));
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  out.close();
  return rq::load_input(path);
}

/// One row: flatten (refinement, intrinsic flips and angle error), then quad at `faces`.
void run(const std::string& name, const rq::TriangleArrays& shape, const rq::LoadedInput& input, const rq::ConeSpec& cones,
         const std::string& cone_kind, int faces, Tally& tally) {
  ++tally.cases;
  std::string flatten_text, quad_text;
  try {
    const rq::FlattenResult flat = rq::flatten(input, cones);
    ++tally.flatten_ok;
    if (flat.refinement_vertices == 0) ++tally.without_refinement;
    if (flat.metric.flips > 0) ++tally.with_flips;
    char text[160];
    std::snprintf(text, sizeof text, "%d vertices inserted, %d flips, angle error %.1e", flat.refinement_vertices,
                  flat.metric.flips, flat.metric.max_angle_error);
    flatten_text = text;
    rq::QuadOptions options;
    options.faces = faces;
    try {
      const rq::QuadResult q = rq::quad_pipeline(input, cones, options);
      ++tally.quad_valid;
      std::snprintf(text, sizeof text, "valid: %ld quads, min SJ %.3f, Hausdorff %.2f %%", static_cast<long>(q.quads.Q.rows()),
                    q.quality.min_scaled_jacobian, q.hausdorff->symmetric_percent);
      quad_text = text;
    } catch (const std::exception& e) {
      quad_text = "REFUSED: " + rq::test::first_line(e.what(), 110);
    }
  } catch (const std::exception& e) {
    flatten_text = "REFUSED: " + rq::test::first_line(e.what(), 110);
    quad_text = "—";
  }
  std::printf("| %s | %s | %.0f | %d | %s | %s |\n", name.c_str(), cone_kind.c_str(), rq::test::max_aspect_ratio(shape),
              rq::test::max_valence(shape), flatten_text.c_str(), quad_text.c_str());
  std::fflush(stdout);
}

std::vector<Case> cases() {
  std::vector<Case> out = {
      {"needle-fan-50", rq::test::needle_fan_square(50)},
      {"needle-fan-400", rq::test::needle_fan_square(400)},
      {"uv-sphere-64x8", rq::test::uv_sphere(64, 8)},
      {"uv-sphere-200x6", rq::test::uv_sphere(200, 6)},
      {"cad-cylinder-64", rq::test::cad_cylinder(64, 1.0, 3.0)},
      {"cad-cylinder-24-flat", rq::test::cad_cylinder(24, 1.0, 0.2)},
  };
  for (const std::string& name : rq::test::shared_mesh_names()) {
    if (name == "cow_nonmanifold.obj") continue;
    const rq::LoadedInput input = rq::load_input(rq::test::shared_mesh(name));
    out.push_back({name + "-flipped", rq::test::randomly_flipped({input.V, input.F}, 0.2, 1)});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  int faces = 2000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      only = argv[++i];
    } else if (!std::strcmp(argv[i], "--faces") && i + 1 < argc) {
      faces = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: bad_triangulation_sweep [--only NAME] [--faces N]\n");
      return 2;
    }
  }
  const std::string folder = rq::test::temp_dir();
  Tally tally;
  std::printf("| case | cones | max aspect | max valence | flatten | quad --faces %d |\n|---|---|---|---|---|---|\n", faces);
  for (const Case& c : cases()) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    try {
      const rq::LoadedInput input = through_stl(c.mesh, folder, c.name);
      rq::ConeSpec automatic;
      automatic.automatic = true;
      automatic.source = "auto";
      run(c.name, c.mesh, input, rq::test::farthest_point_cones(input), "farthest-point", faces, tally);
      run(c.name, c.mesh, input, automatic, "auto", faces, tally);
    } catch (const std::exception& e) {
      std::printf("| %s | — | | | not loaded: %s | |\n", c.name.c_str(), rq::test::first_line(e.what(), 110).c_str());
    }
  }
  std::filesystem::remove_all(folder);
  std::printf("\n%d cases: flatten accepted %d (%d without refinement, %d with flips), quad valid on %d\n", tally.cases,
              tally.flatten_ok, tally.without_refinement, tally.with_flips, tally.quad_valid);
  return 0;
}
