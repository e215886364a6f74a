// The editor's speed target (issue 16, docs/design.md §16): at 10k vertices an edit shows its new
// quads within 0.5 s. Builds an EditorSession on a served input, computes its initial cones once,
// then times compute_json for a sequence of edits — move a cone to a neighbouring vertex, add a
// (3, 5) pair, delete it — printing each edit's stage seconds (the reply's "seconds") and the total.
// A plain timer, not Google Benchmark: every edit is a different computation, timed once.
//   editor_bench [INPUT CONES] ...   (CONES "" = a domain's own; default: the two-hole rectangle and the eight with 8 cones)
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "editor_session.h"
#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/report.h"
#include "ricciquad/mesh/mesh.h"

namespace {

using rq::ConeEntry;
using rq::ConeSpec;

/// The page's cone list ([{"vertex", "valence", "boundary"}]) as the explicit spec it posts.
ConeSpec spec_of(const nlohmann::json& cones) {
  ConeSpec spec;
  spec.corners = ConeSpec::Corners::List;
  for (const nlohmann::json& c : cones) {
    ConeEntry e;
    e.vertex = c["vertex"].get<int>();
    e.valence = c["valence"].get<int>();
    (c["boundary"].get<bool>() ? spec.corner_list : spec.cones).push_back(e);
  }
  return spec;
}

/// An interior vertex next to `v` that is not a cone of `spec`.
int free_neighbour(const rq::Mesh& mesh, int v, const ConeSpec& spec) {
  for (rq::Halfedge h : mesh.outgoingHalfedges(rq::Vertex{v})) {
    const int w = mesh.head(h).idx;
    bool taken = mesh.isBoundary(rq::Vertex{w});
    for (const ConeEntry& c : spec.cones) taken = taken || *c.vertex == w;
    if (!taken) return w;
  }
  throw std::logic_error("editor_bench: no free neighbour of vertex " + std::to_string(v));
}

/// A free interior vertex `steps` edges away from `v` (breadth first), or next to one.
int free_vertex_near(const rq::Mesh& mesh, int v, int steps, const ConeSpec& spec) {
  std::vector<int> ring = {v}, distance(static_cast<std::size_t>(mesh.nVertices()), -1);
  distance[static_cast<std::size_t>(v)] = 0;
  for (int d = 1; d <= steps; ++d) {
    std::vector<int> next;
    for (int a : ring)
      for (rq::Halfedge h : mesh.outgoingHalfedges(rq::Vertex{a}))
        if (int& seen = distance[static_cast<std::size_t>(mesh.head(h).idx)]; seen < 0) seen = d, next.push_back(mesh.head(h).idx);
    if (next.empty()) break;
    ring = std::move(next);
  }
  return free_neighbour(mesh, ring.front(), spec);
}

/// The stage seconds of `seconds` as " stage s …".
void print_stages(const nlohmann::json& seconds) {
  for (const auto& [stage, s] : seconds.items())
    if (stage != "load" && stage != "total") std::printf(" %s %.3f", stage.c_str(), s.get<double>());
  std::printf("\n");
}

/// What an edit cost before the editor reused anything: a fresh quad_pipeline (with Hausdorff) on
/// `spec`, its wall seconds and stages printed; returns the wall seconds.
double timed_fresh_run(const rq::LoadedInput& input, const ConeSpec& spec) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const rq::QuadResult r = rq::quad_pipeline(input, spec);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  %-22s wall %.3f s  quads %d  flow/seamless iterations %d/%d |", "  fresh quad_pipeline", wall,
                static_cast<int>(r.quads.Q.rows()), r.flat.metric.iterations, r.flat.seamless_metric.iterations);
    print_stages(nlohmann::json::parse(rq::quad_report_json(r))["seconds"]);
    return wall;
  } catch (const rq::Error& e) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  %-22s wall %.3f s  refused\n", "  fresh quad_pipeline", wall);
    return wall;
  }
}

/// Times compute_json on `spec` and prints its stage seconds (or the refusal the page would show);
/// returns the wall seconds.
double timed_compute(rq::server::EditorSession& session, const ConeSpec& spec, const char* edit) {
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json reply;
  try {
    reply = nlohmann::json::parse(session.compute_json(spec, {}));
  } catch (const rq::Error& e) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  %-22s wall %.3f s  refused: %.120s\n", edit, wall, e.what());
    return wall;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The Newton iterations from the report, outside the timing (it measures the Hausdorff distance).
  const nlohmann::json report = nlohmann::json::parse(session.report_text(spec, {}));
  std::printf("  %-22s wall %.3f s  quads %d  flow/seamless iterations %d/%d |", edit, wall, reply["quads"].get<int>(),
              report["conformal"]["iterations"].get<int>(), report["seamless"]["iterations"].get<int>());
  print_stages(reply["stages"]);
  return wall;
}

void bench_input(const std::string& path, const std::string& cones) {
  rq::LoadedInput input = rq::load_input(path);
  const rq::Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  std::printf("%s (%d vertices, cones %s)\n", path.c_str(), mesh.nVertices(), cones.c_str());
  const rq::ConeSpec initial_spec = rq::cone_spec_for(input, cones);
  rq::server::EditorSession session(input, initial_spec, path, {});
  const ConeSpec initial = spec_of(nlohmann::json::parse(session.input_json())["cones"]);
  timed_compute(session, initial, "initial");

  ConeSpec moved = initial;
  int interior = 0;
  while (interior < static_cast<int>(moved.cones.size()) && moved.cones[interior].valence == 4) ++interior;
  if (interior == static_cast<int>(moved.cones.size())) throw std::logic_error("editor_bench: no interior cone to move");
  moved.cones[interior].vertex = free_neighbour(mesh, *moved.cones[interior].vertex, moved);
  ConeSpec added = moved;
  const int three = free_vertex_near(mesh, *moved.cones[interior].vertex, 40, moved);   // away from the cone
  added.cones.push_back(ConeEntry{three, {}, 3});
  added.cones.push_back(ConeEntry{free_vertex_near(mesh, three, 4, added), {}, 5});   // a close pair
  ConeSpec pair_moved = added;
  pair_moved.cones.back().vertex = free_neighbour(mesh, *pair_moved.cones.back().vertex, pair_moved);

  const std::vector<std::pair<const char*, const ConeSpec*>> edits = {
      {"move a cone", &moved}, {"add a (3,5) pair", &added}, {"move the 5", &pair_moved},
      {"delete the pair", &moved}, {"move the cone back", &initial}};
  double total = 0, fresh = 0;
  for (const auto& [edit, spec] : edits) {
    total += timed_compute(session, *spec, edit);
    fresh += timed_fresh_run(input, *spec);
  }
  std::printf("  %zu edits: %.3f s, %.3f s per edit (fresh runs: %.3f s per edit)\n", edits.size(), total,
              total / static_cast<double>(edits.size()), fresh / static_cast<double>(edits.size()));
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::vector<std::pair<std::string, std::string>> inputs;
  for (int i = 1; i + 1 < argc; i += 2) inputs.emplace_back(argv[i], argv[i + 1]);
  if (inputs.empty())
    inputs = {{RQ_EXAMPLES_DIR "/rect-holes-2.json", ""},
              {RQ_EXAMPLES_DIR "/eight.obj", RQ_EXAMPLES_DIR "/eight-8.cones.json"}};
  for (const auto& [path, cones] : inputs) bench_input(path, cones);
}
