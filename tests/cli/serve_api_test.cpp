// The editor's API of `ricciquad serve` called directly, without a socket (src/server/editor_api.h):
// answers re-derived from the request and the served file, malformed requests refused with 400,
// and no path from a request ever reaching the file system.
#include <gtest/gtest.h>

#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_fixtures.h"
#include "editor_api.h"
#include "editor_session.h"

namespace rq {
namespace {

using server::ApiLimits;
using server::EditorApi;
using server::EditorSession;
using server::Reply;
using server::Request;

/// A 12×6 grid of unit squares written as OBJ with one unreferenced vertex first, so the served
/// (validated) mesh numbers every vertex one less than the file does.
struct GridServer {
  std::string dir = test::temp_dir();
  std::string path = test::put_file(dir, "grid.obj", test::with_extra_first_vertex(test::grid_obj_text(12, 6), "v -5 -5 0"));
  LoadedInput input = load_input(path);
  EditorSession session{input, cone_spec_for(input, "none"), path, settings()};
  EditorApi api{session, limits(), {}};

  static server::SessionSettings settings() {
    server::SessionSettings s;
    s.faces = 200;
    return s;
  }
  static ApiLimits limits() {
    ApiLimits l;
    l.max_body_bytes = 512 * 1024;
    return l;
  }
  Reply post(const std::string& route, const std::string& body, std::map<std::string, std::string> params = {}) {
    return api.handle(Request{"POST", route, std::move(params), body});
  }
  Reply get(const std::string& route) { return api.handle(Request{"GET", route, {}, ""}); }
};

/// The four rectangle corners (valence 1) of the served grid, as the page would send them.
std::string corners_spec(const nlohmann::json& info, int skip = -1) {
  nlohmann::json corners = nlohmann::json::array();
  int i = 0;
  for (const auto& c : info["cones"])
    if (i++ != skip) corners.push_back({{"vertex", c["vertex"]}, {"valence", c["valence"]}});
  return nlohmann::json{{"cones", nlohmann::json::array()}, {"corners", corners}}.dump();
}

TEST(ServeApi, InputDescribesTheServedMeshAndItsCorners) {
  GridServer s;
  const Reply r = s.get("/api/input");
  ASSERT_EQ(r.status, 200) << r.body;
  const nlohmann::json info = nlohmann::json::parse(r.body);
  EXPECT_EQ(info["name"], "grid.obj");
  EXPECT_EQ(info["euler"], 1);
  EXPECT_EQ(info["required"], 4);
  ASSERT_EQ(info["boundary"].size(), 13u * 7u);   // the unreferenced vertex is not served
  EXPECT_EQ(info["scene"]["surface"]["vertices"].size(), 3u * 13u * 7u);
  int boundary = 0;
  for (const auto& b : info["boundary"]) boundary += b.get<int>();
  EXPECT_EQ(boundary, 2 * (12 + 6));
  ASSERT_EQ(info["cones"].size(), 4u);   // corners "auto" finds the rectangle's corners
  for (const auto& c : info["cones"]) {
    EXPECT_TRUE(c["boundary"].get<bool>());
    EXPECT_EQ(c["valence"], 1);
  }
}

TEST(ServeApi, ComputeGivesQuadsWhoseSingularVerticesAreTheCones) {
  GridServer s;
  const nlohmann::json info = nlohmann::json::parse(s.get("/api/input").body);
  const Reply r = s.post("/api/compute", corners_spec(info));
  ASSERT_EQ(r.status, 200) << r.body;
  const nlohmann::json result = nlohmann::json::parse(r.body);
  EXPECT_TRUE(result["ok"].get<bool>());
  EXPECT_EQ(result["gauss_bonnet"]["prescribed"], 4);
  EXPECT_EQ(result["singular"], 4);
  const auto& quads = result["scene"]["quads"];
  EXPECT_EQ(quads["faces"].size(), 4 * result["quads"].get<std::size_t>());
  EXPECT_GT(result["quads"].get<int>(), 50);
  EXPECT_EQ(result["cones"], info["cones"]);
}

TEST(ServeApi, GaussBonnetViolationIsARefusalInWordsAndTheApiKeepsAnswering) {
  GridServer s;
  const nlohmann::json info = nlohmann::json::parse(s.get("/api/input").body);
  const Reply bad = s.post("/api/compute", corners_spec(info, 0));
  EXPECT_EQ(bad.status, 422) << bad.body;
  const nlohmann::json refusal = nlohmann::json::parse(bad.body);
  EXPECT_FALSE(refusal["ok"].get<bool>());
  EXPECT_TRUE(test::mentions(refusal["error"], "gauss")) << refusal["error"];
  EXPECT_EQ(s.post("/api/compute", corners_spec(info)).status, 200);
}

TEST(ServeApi, MalformedRequestsGet400WithAMessage) {
  GridServer s;
  for (const std::string& body : std::vector<std::string>{"not json", "[1, 2]", R"({"cones": [{"vertex": 3, "valence": 0}]})",
                                                          R"({"cones": [{"vertex": 3}], "corners": 7})", ""}) {
    const Reply r = s.post("/api/compute", body);
    EXPECT_EQ(r.status, 400) << body << ": " << r.body;
    EXPECT_FALSE(nlohmann::json::parse(r.body)["error"].get<std::string>().empty()) << body;
  }
  nlohmann::json many = {{"cones", nlohmann::json::array()}};
  for (int i = 0; i < 10001; ++i) many["cones"].push_back({{"vertex", 1}, {"valence", 5}});
  const Reply r = s.post("/api/compute", many.dump());
  EXPECT_EQ(r.status, 400);
  EXPECT_TRUE(test::mentions(r.body, "at most 10000")) << r.body;
  EXPECT_EQ(s.get("/api/input").status, 200);   // still serving
}

TEST(ServeApi, OversizedBodiesUnknownRoutesAndMethodsAreRefused) {
  GridServer s;
  EXPECT_EQ(s.post("/api/compute", std::string(512 * 1024 + 1, ' ')).status, 413);
  EXPECT_EQ(s.get("/api/nothing").status, 404);
  EXPECT_EQ(s.get("/api/compute").status, 405);
  EXPECT_EQ(s.post("/api/input", "{}").status, 405);
  const Reply page = s.get("/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.content_type.find("text/html"), std::string::npos);
  EXPECT_NE(page.body.find("<script>"), std::string::npos);
}

TEST(ServeApi, NoPathInARequestIsEverOpenedOrWritten) {
  GridServer s;
  const std::string secret = test::put_file(s.dir, "secret.json", R"({"cones": [], "corners": "auto"})");
  // A spec naming a file, a body that is a path, a format that is a path: all refused unread.
  const std::vector<std::string> bodies = {R"({"cones": [], "file": ")" + secret + "\"}", secret,
                                          R"({"source": ")" + secret + "\"}"};
  for (const std::string& body : bodies) {
    const Reply r = s.post("/api/compute", body);
    EXPECT_EQ(r.status, 400) << body;
    EXPECT_FALSE(test::mentions(r.body, "corners\": \"auto")) << r.body;
  }
  const nlohmann::json info = nlohmann::json::parse(s.get("/api/input").body);
  const std::string target = s.dir + "/written";
  for (const std::string& format : std::vector<std::string>{"../written", target, "obj/../../x", "exe"}) {
    const Reply r = s.post("/api/export/mesh", corners_spec(info), {{"format", format}});
    EXPECT_EQ(r.status, 400) << format << ": " << r.body;
  }
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_FALSE(std::filesystem::exists(target + ".obj"));
}

TEST(ServeApi, ExportedSpecNamesTheFilesVerticesAndQuadRunsItAsServed) {
  GridServer s;
  const nlohmann::json info = nlohmann::json::parse(s.get("/api/input").body);
  const Reply spec = s.post("/api/export/spec", corners_spec(info));
  ASSERT_EQ(spec.status, 200) << spec.body;
  EXPECT_EQ(spec.download_name, "grid.cones.json");
  const nlohmann::json file = nlohmann::json::parse(spec.body);
  ASSERT_EQ(file["corners"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)   // the file has the unreferenced vertex 0 before the served ones
    EXPECT_EQ(file["corners"][i]["vertex"].get<int>(), info["cones"][i]["vertex"].get<int>() + 1);

  const Reply mesh = s.post("/api/export/mesh", corners_spec(info), {{"format", "off"}});
  ASSERT_EQ(mesh.status, 200) << mesh.body;
  EXPECT_EQ(mesh.download_name, "grid.quad.off");
  const Reply report = s.post("/api/export/report", corners_spec(info));
  ASSERT_EQ(report.status, 200);
  const int quads = nlohmann::json::parse(report.body)["quad_mesh"]["faces"].get<int>();
  std::istringstream off(mesh.body);
  std::string magic;
  int nv = 0, nf = 0;
  off >> magic >> nv >> nf;
  EXPECT_EQ(magic, "OFF");
  EXPECT_EQ(nf, quads);

  // The CLI on the file and the exported spec makes the same mesh.
  const std::string cones = test::put_file(s.dir, "grid.cones.json", spec.body), out = s.dir + "/cli.off";
  const test::CliResult r = test::run_cli({"quad", s.path, "--cones", cones, "-o", out, "--faces", "200", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_text(out), mesh.body);
}

TEST(ServeApi, AutomaticConesBalanceGaussBonnet) {
  GridServer s;
  const Reply r = s.post("/api/auto", "");
  ASSERT_EQ(r.status, 200) << r.body;
  int units = 0;
  const nlohmann::json cones = nlohmann::json::parse(r.body)["cones"];
  for (const auto& c : cones)
    units += (c["boundary"].get<bool>() ? 2 : 4) - c["valence"].get<int>();
  EXPECT_EQ(units, 4);
}

TEST(ServeApi, ANewerComputeSupersedesAStaleOneAndProgressAnswersMeanwhile) {
  GridServer s;
  const nlohmann::json info = nlohmann::json::parse(s.get("/api/input").body);
  auto first = std::async(std::launch::async, [&] { return s.post("/api/compute", corners_spec(info)); });
  // /api/progress never waits for the computation: poll it until the first one runs.
  while (!nlohmann::json::parse(s.get("/api/progress").body)["busy"].get<bool>() &&
         first.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
  }
  nlohmann::json other = nlohmann::json::parse(corners_spec(info));
  other["cones"].push_back({{"vertex", 40}, {"valence", 3}});
  other["cones"].push_back({{"vertex", 50}, {"valence", 5}});
  const Reply second = s.post("/api/compute", other.dump());
  const Reply stale = first.get();
  EXPECT_EQ(second.status, 200) << second.body;
  EXPECT_TRUE(stale.status == 200 || stale.status == 409) << stale.status << " " << stale.body;
  if (stale.status == 409) {
    EXPECT_TRUE(test::mentions(stale.body, "newer"));
  }
}

}  // namespace
}  // namespace rq
