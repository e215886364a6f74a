// ricciquad command-line front end (docs/design.md §12); each subcommand lives in app/command_*.cpp.
#include <iostream>

#include "cli_common.h"

int main(int argc, char** argv) {
  using namespace rq::cli;
  try {
    CLI::App root{"ricciquad: quad meshes from flat cone metrics (Chen et al., \"Metric Based "
                  "Quadrilateral Mesh Generation\").\nRun `ricciquad <command> --help` for a command's options.",
                  "ricciquad"};
    root.require_subcommand(1);
    root.set_version_flag("--version", "ricciquad 0.1.0");
    const std::vector<Command> commands = {add_demo_command(root), add_info_command(root), add_domain_command(root),
                                           add_refine_command(root), add_flatten_command(root),
                                           add_quad_command(root), add_cones_command(root), add_batch_command(root),
                                           add_serve_command(root)};
    try {
      root.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return report_parse_error(root, e);
    }
    for (const Command& c : commands)
      if (c.app->parsed()) return run_guarded(c.app->get_name(), c.run);
    return kUsage;
  } catch (const std::exception& e) {
    std::cerr << "ricciquad: error: " << internal_error_text(e) << std::endl;
    return kInternal;
  } catch (...) {
    std::cerr << "ricciquad: error: internal error of unknown type (please report this)" << std::endl;
    return kInternal;
  }
}
