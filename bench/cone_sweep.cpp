// Reliability sweep of the quad pipeline on cone sets nobody tuned (docs/design.md §10, bench/RESULTS.md):
// every shared mesh (but the non-manifold cow) with farthest-point cones, and random placements of
// each examples/ domain's cone set, at the default size and at --faces 2000. Prints one row per
// case and the counts: valid quad meshes, refusals by `quad`, and cases `flatten` itself refuses
// (not counted against `quad`).
//
// Usage: build/bench/cone_sweep [--placements 20] [--seed 1] [--only NAME] [--faces-only N] [--dump DIR]
// (--dump writes every case `quad` or `flatten` refuses as a file the CLI takes: DIR/NAME.json, a domain spec
// or a mesh's cone spec.)
#include <Eigen/Core>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/domain/domain.h"
#include "ricciquad/domain/polygon.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"
#include "cone_sets.h"
#include "test_support.h"

namespace {

struct Case {
  std::string name;
  rq::LoadedInput input;
  rq::ConeSpec cones;
  std::string spec_json;   // the case as a file the CLI reads: a domain spec, or the mesh's cone spec
};

struct Tally {
  int valid = 0, refused = 0, flatten_refused = 0;
};

/// Runs `quad` on one case at `faces` (0: the default size) and prints its row; a refused case's
/// spec is written to `dump` (when not empty) so the CLI can re-run it.
void run_case(const Case& c, int faces, Tally& tally, const std::string& dump) {
  rq::QuadOptions options;
  options.faces = faces;
  const auto start = std::chrono::steady_clock::now();
  std::string failure, kind;
  rq::QuadResult result;
  try {
    result = rq::quad_pipeline(c.input, c.cones, options);
  } catch (const rq::InputError& e) {
    failure = e.what(), kind = "input";
  } catch (const rq::NumericalError& e) {
    failure = e.what(), kind = "numerical";
  } catch (const std::exception& e) {
    failure = e.what(), kind = "INTERNAL";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string size = faces > 0 ? std::to_string(faces) : "default";
  if (failure.empty()) {
    ++tally.valid;
    std::printf("| %s | %s | valid | %ld quads, %zu singular, min SJ %.3f, Hausdorff %.2f %% | %.2f |\n", c.name.c_str(),
                size.c_str(), static_cast<long>(result.quads.Q.rows()), result.quads.singular_vertices.size(),
                result.quality.min_scaled_jacobian, result.hausdorff->symmetric_percent, seconds);
  } else {
    bool flatten_ok = true;
    try {
      rq::flatten(c.input, c.cones);
    } catch (const std::exception&) {
      flatten_ok = false;
    }
    (flatten_ok ? tally.refused : tally.flatten_refused) += 1;
    if (!dump.empty()) {
      std::filesystem::create_directories(dump);
      rq::test::write_text(dump + "/" + c.name + ".json", c.spec_json);
    }
    std::printf("| %s | %s | %s (%s) | %s | %.2f |\n", c.name.c_str(), size.c_str(),
                flatten_ok ? "REFUSED" : "flatten refuses", kind.c_str(), rq::test::first_line(failure, 150).c_str(), seconds);
  }
  std::fflush(stdout);
}

/// A number with all its digits.
std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

/// A domain spec as JSON text parse_domain_spec reads back (polygon holes and circles).
std::string domain_json(const rq::DomainSpec& d) {
  auto points = [](const Eigen::MatrixXd& P) {
    std::string out = "[";
    for (Eigen::Index k = 0; k < P.rows(); ++k) out += (k ? ", [" : "[") + number(P(k, 0)) + ", " + number(P(k, 1)) + "]";
    return out + "]";
  };
  std::string out = "{\"outer\": {\"polygon\": " + points(d.outer) + "}, \"holes\": [";
  for (std::size_t k = 0; k < d.holes.size(); ++k) {
    const rq::DomainHole& h = d.holes[k];
    out += k ? ", " : "";
    out += h.polygon.rows() > 0 ? "{\"polygon\": " + points(h.polygon) + "}"
                                : "{\"circle\": {\"center\": [" + number(h.center.x()) + ", " + number(h.center.y()) +
                                      "], \"radius\": " + number(h.radius) + "}}";
  }
  out += "], ";
  out += d.mesh_size > 0 ? "\"mesh_size\": " + number(d.mesh_size)
                         : "\"target_vertices\": " + std::to_string(d.target_vertices);
  const std::string cones = rq::cone_spec_json(d.cones);   // {"cones": [...], "corners": ...}
  return out + ", " + cones.substr(cones.find('{') + 1);
}

/// Distance from q to the domain's boundary (outer polygon and holes).
double boundary_distance(const rq::DomainSpec& d, const Eigen::Vector2d& q) {
  double distance = rq::distance_to_polygon(d.outer, q);
  for (const rq::DomainHole& h : d.holes)
    distance = std::min(distance, h.polygon.rows() > 0 ? rq::distance_to_polygon(h.polygon, q)
                                                       : std::abs((q - h.center).norm() - h.radius));
  return distance;
}

bool inside_domain(const rq::DomainSpec& d, const Eigen::Vector2d& q) {
  if (!rq::point_in_polygon(d.outer, q)) return false;
  for (const rq::DomainHole& h : d.holes)
    if (h.polygon.rows() > 0 ? rq::point_in_polygon(h.polygon, q) : (q - h.center).norm() < h.radius) return false;
  return true;
}

/// The domain with its interior cones (same valences) moved to uniform random points at least
/// `margin` from the boundary and from each other.
rq::DomainSpec random_placement(rq::DomainSpec d, std::mt19937& rng) {
  const Eigen::Vector2d lo = d.outer.colwise().minCoeff().transpose(), hi = d.outer.colwise().maxCoeff().transpose();
  std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y());
  const double margin = 0.1 * std::sqrt(rq::domain_area(d));
  std::vector<Eigen::Vector2d> placed;
  for (rq::ConeEntry& cone : d.cones.cones) {
    for (int attempt = 0;; ++attempt) {
      if (attempt > 100000) throw std::runtime_error("cone_sweep: no room for the random cones");
      const Eigen::Vector2d q(x(rng), y(rng));
      if (!inside_domain(d, q) || boundary_distance(d, q) < margin) continue;
      bool apart = true;
      for (const Eigen::Vector2d& p : placed) apart = apart && (p - q).norm() >= margin;
      if (!apart) continue;
      placed.push_back(q);
      cone.position = Eigen::Vector3d(q.x(), q.y(), 0);
      cone.vertex.reset();
      break;
    }
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  int placements = 20, seed = 1, faces_only = -1;
  std::string only, dump;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] {
      if (i + 1 >= argc) throw std::runtime_error("cone_sweep: " + a + " needs a value");
      return std::string(argv[++i]);
    };
    if (a == "--placements") placements = std::stoi(value());
    else if (a == "--seed") seed = std::stoi(value());
    else if (a == "--only") only = value();
    else if (a == "--faces-only") faces_only = std::stoi(value());
    else if (a == "--dump") dump = value();
    else {
      std::fprintf(stderr, "usage: cone_sweep [--placements 20] [--seed 1] [--only NAME] [--faces-only N (0: default)] [--dump DIR]\n");
      return 2;
    }
  }
  std::vector<int> sizes{0, 2000};
  if (faces_only >= 0) sizes = {faces_only};
  Tally meshes, domains;
  std::printf("| case | faces | result | quads / error | s |\n|---|---|---|---|---|\n");
  for (const std::string& name : rq::test::shared_mesh_names()) {
    if (name == "cow_nonmanifold.obj" || (!only.empty() && name.find(only) == std::string::npos)) continue;
    Case c{name, rq::load_input(rq::test::shared_mesh(name)), {}, {}};
    c.cones = rq::test::farthest_point_cones(c.input);
    rq::ConeSpec in_file = c.cones;   // the cone file names the file's vertices
    for (auto* list : {&in_file.cones, &in_file.corner_list})
      for (rq::ConeEntry& e : *list) e.vertex = c.input.input_vertex[static_cast<std::size_t>(*e.vertex)];
    c.spec_json = rq::cone_spec_json(in_file);
    for (int faces : sizes) run_case(c, faces, meshes, dump);
  }
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::vector<std::filesystem::path> specs;
  for (const auto& entry : std::filesystem::directory_iterator(rq::test::example("")))
    if (entry.path().extension() == ".json" && entry.path().filename().string().find(".cones.") == std::string::npos)
      specs.push_back(entry.path());
  std::sort(specs.begin(), specs.end());
  for (const std::filesystem::path& path : specs) {
    const std::string stem = path.stem().string();
    if (!only.empty() && stem.find(only) == std::string::npos) continue;
    const rq::DomainSpec spec = rq::read_domain_spec(path.string());
    for (int k = 0; k < placements; ++k) {
      const rq::DomainSpec placed = random_placement(spec, rng);
      Case c{stem + "#" + std::to_string(k), rq::load_domain(placed), {}, domain_json(placed)};
      c.cones = rq::cone_spec_for(c.input, "");
      for (int faces : sizes) run_case(c, faces, domains, dump);
    }
  }
  std::printf("\nshared meshes: %d valid, %d refused by quad, %d refused by flatten\n", meshes.valid, meshes.refused,
              meshes.flatten_refused);
  std::printf("domains: %d valid, %d refused by quad, %d refused by flatten\n", domains.valid, domains.refused,
              domains.flatten_refused);
  return 0;
}
