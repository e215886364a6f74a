// `ricciquad demo [--out DIR]`: the pipeline on the built-in rectangle with two holes.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "ricciquad/viewer/demo.h"
#include "ricciquad/pipeline/report.h"

namespace rq::cli {

Command add_demo_command(CLI::App& root) {
  struct Options {
    std::string out = "ricciquad-demo";
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "demo", "Run the pipeline on the built-in default domain: the paper's rectangle [0,4]x[0,2] with two "
              "circular holes, about 10,500 vertices, 4 interior cones of valence 5 (= examples/rect-holes-4.json). "
              "Writes the spec, the mesh, the flattened mesh with uv, the quad mesh, its skeleton, the report and "
              "pictures (SVG, PNG, and a self-contained 3D HTML view) into the folder.");
  app->add_option("--out", opt->out, "Folder for the demo's files (created if missing)")->capture_default_str();
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            const ProgressSink progress = stderr_progress("demo", opt->quiet);
            const DemoMesh demo = demo_mesh(opt->out, progress);
            std::cout << "wrote " << demo.spec_path << " and " << demo.mesh_path << "\n" << mesh_info_text(demo.info);
            print_warnings("demo", demo.input.warnings.messages);
            const QuadResult result = demo_quad(demo, progress);
            std::cout << flatten_summary_text(result.flat) << quad_summary_text(result) << "wrote "
                      << demo.flat_path << ", " << demo.quad_path << " (" << result.quads.Q.rows() << " quads), "
                      << demo.skeleton_path << " and " << demo.report_path << "\n"
                      << "drew " << demo.svg_path << ", " << demo.png_path << " and " << demo.html_path
                      << " (open it in a browser: the 3D view with a toggle per layer)\n";
            return kOk;
          }};
}

}  // namespace rq::cli
