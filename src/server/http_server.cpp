// cpp-httplib glue: every method and path goes to EditorApi::handle, which decides.
#include "http_server.h"

#include <httplib.h>

#include "ricciquad/core/error.h"

namespace rq::server {

void serve_http(EditorApi& api, const HttpOptions& options, const std::function<void(const std::string&)>& on_listening) {
  httplib::Server http;
  http.set_payload_max_length(options.max_body_bytes);
  const auto handler = [&api](const httplib::Request& in, httplib::Response& out) {
    Request request{in.method, in.path, {}, in.body};
    for (const auto& [key, value] : in.params) request.params.emplace(key, value);
    const Reply reply = api.handle(request);
    out.status = reply.status;
    if (!reply.download_name.empty())
      out.set_header("Content-Disposition", "attachment; filename=\"" + reply.download_name + "\"");
    out.set_header("Cache-Control", "no-store");
    out.set_content(reply.body, reply.content_type.c_str());
  };
  http.Get(".*", handler);
  http.Post(".*", handler);
  http.Put(".*", handler);
  http.Delete(".*", handler);
  http.Patch(".*", handler);
  http.set_exception_handler([](const httplib::Request&, httplib::Response& out, std::exception_ptr) {
    out.status = 500;
    out.set_content(R"({"ok":false,"kind":"internal","error":"internal error in the HTTP layer"})", "application/json");
  });
  http.set_error_handler([](const httplib::Request&, httplib::Response& out) {
    if (out.body.empty())   // httplib's own refusals (e.g. 413 for a body over the limit) get a message too
      out.set_content(out.status == 413 ? R"({"ok":false,"kind":"size","error":"the request body is over --max-request-bytes"})"
                                        : R"({"ok":false,"kind":"request","error":"the HTTP request was refused"})",
                      "application/json");
  });
  const int port = options.port == 0 ? http.bind_to_any_port(options.host)
                                     : (http.bind_to_port(options.host, options.port) ? options.port : -1);
  if (port < 0)
    throw InputError("serve: cannot listen on " + options.host + ":" + std::to_string(options.port) +
                     " (in use, or not an address of this machine); choose another --port or --host");
  on_listening("http://" + options.host + ":" + std::to_string(port) + "/");
  if (!http.listen_after_bind()) throw InputError("serve: the server on " + options.host + " stopped listening");
}

}  // namespace rq::server
