// Load test of `ricciquad serve` on loopback: 200 mixed requests from 8 concurrent clients (malformed
// JSON, oversized bodies, unknown keys, input requests and concurrent computes); the server answers every
// one with the status its kind calls for, keeps running, and its resident memory stays bounded.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_fixtures.h"
#include "serve_process.h"

namespace rq {
namespace {

/// Resident memory of process `pid` in KiB (VmRSS of /proc/PID/status), or -1.
long resident_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

TEST(ServeLoad, AnswersTwoHundredMixedConcurrentRequestsWithBoundedMemory) {
  const std::string dir = test::temp_dir();
  const std::string mesh = test::put_file(dir, "grid.obj", test::grid_obj_text(20, 10));
  test::ServeProcess serve({mesh, "--cones", "none", "--faces", "150", "--max-request-bytes", "65536"});
  ASSERT_GT(serve.port(), 0) << serve.first_line();
  const auto info_reply = serve.client().Get("/api/input");
  ASSERT_TRUE(info_reply);
  const nlohmann::json info = nlohmann::json::parse(info_reply->body);
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& c : info["cones"]) corners.push_back({{"vertex", c["vertex"]}, {"valence", c["valence"]}});
  std::vector<int> interior;
  for (std::size_t v = 0; v < info["boundary"].size(); ++v)
    if (info["boundary"][v] == 0) interior.push_back(static_cast<int>(v));
  ASSERT_GT(interior.size(), 100u);
  const std::string balanced_corners = nlohmann::json{{"cones", nlohmann::json::array()}, {"corners", corners}}.dump();
  ASSERT_EQ(serve.client().Post("/api/compute", balanced_corners, "application/json")->status, 200);
  const long memory_before = resident_kib(serve.pid());
  ASSERT_GT(memory_before, 0);

  constexpr int kRequests = 200, kClients = 8;
  std::atomic<int> next{0}, unanswered{0}, wrong{0}, computed{0};
  std::vector<std::string> failures(kClients);
  auto client_loop = [&](int who) {
    httplib::Client client = serve.client();
    for (int i = next++; i < kRequests; i = next++) {
      std::string route = "/api/compute", body;
      std::vector<int> allowed;
      switch (i % 5) {
        case 0: body = "{\"cones\": [{\"vertex\": " + std::to_string(i); allowed = {400}; break;   // malformed JSON
        case 1: body = std::string(100000, '['); allowed = {413}; break;                           // over the limit
        case 2: body = R"({"cones": [], "path": "/etc/passwd"})"; allowed = {400}; break;          // unknown key
        case 3: route = "/api/input"; allowed = {200}; break;
        default: {   // a (3, 5) pair keeps Gauss–Bonnet; the pipeline may still refuse a placement (422)
          nlohmann::json spec = nlohmann::json::parse(balanced_corners);
          const std::size_t a = (7 * static_cast<std::size_t>(i)) % interior.size(), b = (a + interior.size() / 2) % interior.size();
          spec["cones"] = {{{"vertex", interior[a]}, {"valence", 3}}, {{"vertex", interior[b]}, {"valence", 5}}};
          body = spec.dump();
          allowed = {200, 409, 422};
        }
      }
      const auto reply = route == "/api/input" ? client.Get(route) : client.Post(route, body, "application/json");
      if (!reply) {
        ++unanswered;
        continue;
      }
      computed += i % 5 == 4 && reply->status == 200;
      if (std::find(allowed.begin(), allowed.end(), reply->status) == allowed.end()) {
        ++wrong;
        failures[static_cast<std::size_t>(who)] += "request " + std::to_string(i) + ": " + std::to_string(reply->status) +
                                                   " " + reply->body.substr(0, 200) + "\n";
      }
    }
  };
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) clients.emplace_back(client_loop, c);
  for (std::thread& t : clients) t.join();

  std::string all;
  for (const std::string& f : failures) all += f;
  EXPECT_EQ(unanswered.load(), 0);
  EXPECT_EQ(wrong.load(), 0) << all;
  EXPECT_GT(computed.load(), 0);
  EXPECT_TRUE(serve.alive());
  const auto after = serve.client().Get("/api/input");   // still serving
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
  const long memory_after = resident_kib(serve.pid());
  EXPECT_LT(memory_after, memory_before + 256 * 1024) << memory_before << " KiB before, " << memory_after << " after";
}

}  // namespace
}  // namespace rq
