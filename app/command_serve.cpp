// `ricciquad serve INPUT [--cones C.json] [--port P] [--host H] [--size H | --faces N]`: the
// interactive editor of cones in the browser, over the quad pipeline (docs/cli.md, `serve`).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "editor_api.h"
#include "editor_session.h"
#include "http_server.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq::cli {

Command add_serve_command(CLI::App& root) {
  struct Options {
    std::string input, cones, host = "127.0.0.1";
    int port = 8765;
    double size = 0;
    int faces = 0;
    std::size_t max_request_bytes = 1 << 20;
    bool quiet = false;
    AutoConeFlags auto_cones;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "serve", "Edit the cones of INPUT in the browser: serves an editor page and a JSON API over the quad "
               "pipeline; the quads recompute whenever Gauss-Bonnet holds. Only INPUT is ever read.");
  app->add_option("INPUT", opt->input, "Mesh file (.obj .off .ply .stl), CAD model (.step .stp .iges .igs .brep .geo) or planar domain spec (.json)")->required();
  app->add_option("--cones", opt->cones, kConesOptionHelp);
  app->add_option("--port", opt->port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  app->add_option("--host", opt->host, "Address to listen on (the default is loopback only)")->capture_default_str();
  app->add_option("--max-request-bytes", opt->max_request_bytes, "Largest request body accepted (bytes)")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 30))
      ->capture_default_str();
  add_size_flags(*app, opt->size, opt->faces);
  add_auto_cone_flags(*app, opt->auto_cones);
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            const ProgressSink progress = stderr_progress("serve", opt->quiet);
            LoadedInput input = load_input(opt->input, progress, {opt->size, opt->faces});
            print_warnings("serve", input.warnings.messages);
            server::SessionSettings settings;
            settings.size = opt->size;
            settings.faces = opt->faces;
            opt->auto_cones.apply(settings.auto_cones);
            settings.auto_cones.progress = progress;
            const ConeSpec initial = cone_spec_for(input, opt->cones);
            server::EditorSession session(std::move(input), initial, opt->input, settings);
            server::ApiLimits limits;
            limits.max_body_bytes = opt->max_request_bytes;
            server::EditorApi api(session, limits, progress);
            server::HttpOptions http;
            http.host = opt->host;
            http.port = opt->port;
            http.max_body_bytes = opt->max_request_bytes;
            server::serve_http(api, http, [](const std::string& url) {
              std::cout << "ricciquad serve: open " << url << " (Ctrl-C stops the server)" << std::endl;
            });
            return kOk;
          }};
}

}  // namespace rq::cli
