// `ricciquad refine MESH -o OUT [--times N]`: Loop subdivision keeping the input's vertex order.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/refine.h"

namespace rq::cli {

Command add_refine_command(CLI::App& root) {
  struct Options {
    std::string mesh, out;
    int times = 1;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "refine", "Loop subdivision: each round splits every triangle in four. Boundaries stay boundaries, the "
                "input's vertices keep their indices (so a cone spec by vertex index stays valid), new vertices "
                "follow them.");
  app->add_option("MESH", opt->mesh, "Mesh file (.obj .off .ply .stl), CAD model (.step .stp .iges .igs .brep .geo) or planar domain spec (.json)")->required();
  app->add_option("-o,--output", opt->out,
                  "Output mesh (.obj .off .ply, or .msh .vtk .vtu .inp with named boundary groups), "
                  "written atomically")
      ->required();
  app->add_option("-n,--times", opt->times, "Rounds of subdivision (the output may have at most 50,000,000 faces)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            const ProgressSink progress = stderr_progress("refine", opt->quiet);
            const LoadedInput input = load_input(opt->mesh, progress);
            print_warnings("refine", input.warnings.messages);
            if (progress) progress("subdividing " + std::to_string(opt->times) + " times");
            const TriangleArrays refined = refine_mesh(input.V, input.F, opt->times);
            write_mesh(opt->out, refined.V, refined.F);
            std::cout << "wrote " << opt->out << ": " << refined.V.rows() << " vertices, " << refined.F.rows()
                      << " faces\n";
            return kOk;
          }};
}

}  // namespace rq::cli
