// Routing and guards of the editor's API.
#include "editor_api.h"

#include <nlohmann/json.hpp>

#include "editor_files.h"
#include "editor_page.h"
#include "ricciquad/core/error.h"

namespace rq::server {

namespace {

/// Thrown from the progress sink when a newer compute arrived: stops the stale one between stages.
struct Superseded {};

/// A request the client got wrong (HTTP 400).
struct BadRequest {
  std::string message;
};

Reply json_reply(std::string body) {
  Reply r;
  r.body = std::move(body);
  return r;
}

Reply download(std::string body, std::string content_type, std::string name) {
  Reply r;
  r.body = std::move(body);
  r.content_type = std::move(content_type);
  r.download_name = std::move(name);
  return r;
}

/// Marks the session busy for the lifetime of a computation.
class BusyFlag {
 public:
  BusyFlag(std::mutex& mutex, bool& busy, std::string& stage) : mutex_(mutex), busy_(busy) {
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ = true;
    stage = "starting";
  }
  ~BusyFlag() {
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ = false;
  }

 private:
  std::mutex& mutex_;
  bool& busy_;
};

}  // namespace

Reply error_reply(int status, const std::string& kind, const std::string& message) {
  Reply r;
  r.status = status;
  r.body = nlohmann::json{{"ok", false}, {"kind", kind}, {"error", message}}.dump();
  return r;
}

EditorApi::EditorApi(EditorSession& session, ApiLimits limits, ProgressSink log)
    : session_(session), limits_(limits), log_(std::move(log)) {}

ConeSpec EditorApi::parse_spec(const std::string& body) const {
  ConeSpec spec;
  try {
    spec = parse_cone_spec(body, "request");
  } catch (const InputError& e) {
    throw BadRequest{e.what()};
  }
  const std::size_t n = spec.cones.size() + spec.corner_list.size();
  if (n > limits_.max_cones)
    throw BadRequest{"request: " + std::to_string(n) + " cones and corners, at most " +
                     std::to_string(limits_.max_cones) + " are accepted"};
  spec.source = "editor";
  return spec;
}

ProgressSink EditorApi::progress_for(std::uint64_t generation) {
  return [this, generation](const std::string& line) {
    {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      stage_ = line;
    }
    if (log_) log_(line);
    if (generation_.load() != generation) throw Superseded{};
  };
}

Reply EditorApi::progress_reply() {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  return json_reply(nlohmann::json{{"busy", busy_}, {"stage", stage_}}.dump());
}

Reply EditorApi::route(const Request& q) {
  const bool get = q.method == "GET", post = q.method == "POST";
  if (q.path == "/" || q.path == "/index.html") {
    if (!get) return error_reply(405, "method", "use GET for " + q.path);
    Reply page = json_reply(editor_page());
    page.content_type = "text/html; charset=utf-8";
    return page;
  }
  if (q.path == "/favicon.ico") return Reply{204, "image/x-icon", "", ""};   // browsers ask; there is none
  if (q.path == "/api/progress") return get ? progress_reply() : error_reply(405, "method", "use GET for " + q.path);
  if (q.path == "/api/input") {
    if (!get) return error_reply(405, "method", "use GET for " + q.path);
    std::lock_guard<std::mutex> lock(session_mutex_);
    return json_reply(session_.input_json());
  }
  const bool known = q.path == "/api/compute" || q.path == "/api/auto" || q.path == "/api/export/spec" ||
                     q.path == "/api/export/mesh" || q.path == "/api/export/report";
  if (!known) return error_reply(404, "route", "no such route: " + q.path);
  if (!post) return error_reply(405, "method", "use POST for " + q.path);

  if (q.path == "/api/auto") {
    std::lock_guard<std::mutex> lock(session_mutex_);
    BusyFlag busy(progress_mutex_, busy_, stage_);
    return json_reply(session_.automatic_cones_json());
  }
  const ConeSpec spec = parse_spec(q.body);
  if (q.path == "/api/export/spec") {
    std::lock_guard<std::mutex> lock(session_mutex_);
    const std::string name = session_.stem() + (session_.from_domain() ? ".edited.json" : ".cones.json");
    return download(session_.spec_file_text(spec), "application/json", name);
  }
  std::string format;
  if (q.path == "/api/export/mesh") {
    const auto f = q.params.find("format");
    format = f == q.params.end() ? "obj" : f->second;
    if (!is_mesh_extension("." + format))
      throw BadRequest{"request: format must be one of obj off ply msh vtk vtu inp, got \"" + format + "\""};
  }
  const std::uint64_t generation = ++generation_;
  std::lock_guard<std::mutex> lock(session_mutex_);
  if (generation_.load() != generation) throw Superseded{};
  BusyFlag busy(progress_mutex_, busy_, stage_);
  const ProgressSink progress = progress_for(generation);
  if (q.path == "/api/compute") return json_reply(session_.compute_json(spec, progress));
  if (q.path == "/api/export/report")
    return download(session_.report_text(spec, progress), "application/json", session_.stem() + ".report.json");
  return download(session_.mesh_file_text(spec, "." + format, progress), "application/octet-stream",
                  session_.stem() + ".quad." + format);
}

Reply EditorApi::handle(const Request& request) {
  if (request.body.size() > limits_.max_body_bytes)
    return error_reply(413, "size", "request body of " + std::to_string(request.body.size()) + " bytes, at most " +
                                        std::to_string(limits_.max_body_bytes) + " are accepted");
  try {
    return route(request);
  } catch (const BadRequest& e) {
    return error_reply(400, "request", e.message);
  } catch (const Superseded&) {
    return error_reply(409, "superseded", "a newer computation replaced this one");
  } catch (const InputError& e) {
    return error_reply(422, "input", e.what());
  } catch (const NumericalError& e) {
    return error_reply(422, "numerical", e.what());
  } catch (const std::exception& e) {
    return error_reply(500, "internal", std::string("internal error: ") + e.what());
  } catch (...) {
    return error_reply(500, "internal", "internal error of unknown type");
  }
}

}  // namespace rq::server
