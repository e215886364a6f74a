// `ricciquad info MESH [--json]`: validation findings and topology (docs/design.md §2).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/mesh_info.h"

namespace rq::cli {

Command add_info_command(CLI::App& root) {
  struct Options {
    std::string path;
    bool json = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "info", "Validate a mesh (or triangulate a domain spec) and print counts, Euler characteristic, genus, "
              "boundary loops and every finding. Exits 3 after printing when the pipeline would refuse the mesh.");
  app->add_option("MESH", opt->path, "Mesh file (.obj .off .ply .stl), CAD model (.step .stp .iges .igs .brep .geo) or planar domain spec (.json)")->required();
  app->add_flag("--json", opt->json,
                "Print JSON: vertices, faces, edges, euler, genus, components, boundary_loops [{edges, length}], "
                "valid, findings [{severity, message}]");
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            const MeshInfo info = input_info(opt->path, stderr_progress("info", opt->quiet));
            std::cout << (opt->json ? mesh_info_json(info) + "\n" : mesh_info_text(info)) << std::flush;
            if (!info.valid()) throw InputError(info.error_summary);
            return kOk;
          }};
}

}  // namespace rq::cli
