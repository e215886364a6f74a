// End-to-end: `ricciquad serve` in a child process on a free loopback port, spoken to over HTTP.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixtures.h"
#include "serve_process.h"

namespace rq {
namespace {

TEST(ServeCommand, ServesThePageOnLoopbackAndSurvivesBadRequests) {
  const std::string dir = test::temp_dir();
  const std::string mesh = test::put_file(dir, "grid.obj", test::grid_obj_text(8, 4));
  test::ServeProcess serve({mesh, "--cones", "none", "--faces", "100", "--max-request-bytes", "4096"});
  ASSERT_GT(serve.port(), 0) << serve.first_line();
  EXPECT_EQ(serve.host(), "127.0.0.1");   // loopback unless --host says otherwise
  httplib::Client client = serve.client();

  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("ricciquad editor"), std::string::npos);

  const auto bad = client.Post("/api/compute", "{\"cones\": [", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_TRUE(test::mentions(bad->body, "json")) << bad->body;

  const auto big = client.Post("/api/compute", std::string(8192, ' '), "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);

  const auto info = client.Get("/api/input");   // still serving after both
  ASSERT_TRUE(info);
  ASSERT_EQ(info->status, 200);
  const nlohmann::json input = nlohmann::json::parse(info->body);
  nlohmann::json spec = {{"cones", nlohmann::json::array()}, {"corners", nlohmann::json::array()}};
  for (const auto& c : input["cones"]) spec["corners"].push_back({{"vertex", c["vertex"]}, {"valence", c["valence"]}});
  const auto computed = client.Post("/api/compute", spec.dump(), "application/json");
  ASSERT_TRUE(computed);
  EXPECT_EQ(computed->status, 200) << computed->body;
  EXPECT_EQ(nlohmann::json::parse(computed->body)["singular"], 4);

  const auto mesh_file = client.Post("/api/export/mesh?format=obj", spec.dump(), "application/json");
  ASSERT_TRUE(mesh_file);
  EXPECT_EQ(mesh_file->status, 200);
  EXPECT_NE(mesh_file->get_header_value("Content-Disposition").find("grid.quad.obj"), std::string::npos);
  EXPECT_TRUE(serve.alive());
}

TEST(ServeCommand, BadInputAndOptionsExitBeforeServing) {
  EXPECT_EQ(test::run_cli({"serve", "/nonexistent/mesh.obj", "--quiet"}).exit_code, 3);
  EXPECT_EQ(test::run_cli({"serve", test::example("eight.obj"), "--port", "70000"}).exit_code, 2);
  const test::CliResult help = test::run_cli({"serve", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(test::mentions(help.out, "--host")) << help.out;
  EXPECT_TRUE(test::mentions(help.out, "--max-request-bytes")) << help.out;
}

}  // namespace
}  // namespace rq
