// The editor's HTTP API (docs/cli.md, `serve`) as a plain function of a request, so it is tested
// without a socket: routing, body limits, one computation at a time, cancellation of stale ones.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "editor_reply.h"
#include "editor_session.h"

namespace rq::server {

/// Bounds on what a request may carry.
struct ApiLimits {
  std::size_t max_body_bytes = 1 << 20;   // --max-request-bytes
  std::size_t max_cones = 10000;          // cones and corners of one spec
};

/// A request as the HTTP layer hands it on: no headers, no paths beyond the route.
struct Request {
  std::string method;   // "GET", "POST", …
  std::string path;     // the route, e.g. "/api/compute"
  std::map<std::string, std::string> params;   // query parameters
  std::string body;
};

/// Routes: GET / (the page), GET /api/input, GET /api/progress, POST /api/compute, POST /api/auto,
/// POST /api/export/spec, POST /api/export/mesh?format=F, POST /api/export/report; POST bodies are
/// cone specs (JSON, vertices of the served mesh). Thread-safe: requests that touch the session
/// run one at a time, and a compute that a newer compute overtakes stops at its next stage (409).
class EditorApi {
 public:
  /// `log` receives the computations' progress lines (may be empty).
  EditorApi(EditorSession& session, ApiLimits limits, ProgressSink log);

  /// The reply to `request`: 200 with JSON (or the page, or a download); 400 for a malformed
  /// request (bad JSON or spec, too many cones, unknown format), 404 / 405 for an unknown route or
  /// method, 409 for a superseded compute, 413 for an oversized body, 422 when a pipeline stage
  /// refuses the cones (the message says why), 500 for a bug. Never throws.
  Reply handle(const Request& request);

 private:
  Reply route(const Request& request);
  ConeSpec parse_spec(const std::string& body) const;
  ProgressSink progress_for(std::uint64_t generation);
  Reply progress_reply();

  EditorSession& session_;
  ApiLimits limits_;
  ProgressSink log_;
  std::mutex session_mutex_;            // one request on the session at a time
  std::atomic<std::uint64_t> generation_{0};   // of the newest compute
  std::mutex progress_mutex_;
  std::string stage_;                   // the running computation's last progress line
  bool busy_ = false;
};

}  // namespace rq::server
