// `ricciquad domain SPEC.json -o MESH`: triangulate a planar domain (docs/design.md §2).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq::cli {

Command add_domain_command(CLI::App& root) {
  struct Options {
    std::string spec, out;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "domain", "Triangulate a planar domain spec with Gmsh; every cone position becomes a mesh vertex.");
  app->add_option("SPEC", opt->spec, "Planar domain spec (.json, see docs/formats.md)")->required();
  app->add_option("-o,--output", opt->out,
                  "Output mesh (.obj .off .ply, or .msh .vtk .vtu .inp with named boundary groups), "
                  "written atomically")
      ->required();
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            const LoadedInput domain = load_domain(read_domain_spec(opt->spec), stderr_progress("domain", opt->quiet));
            write_mesh(opt->out, domain.V, domain.F);
            std::cout << "wrote " << opt->out << ": " << domain.V.rows() << " vertices, " << domain.F.rows()
                      << " faces\n";
            return kOk;
          }};
}

}  // namespace rq::cli
