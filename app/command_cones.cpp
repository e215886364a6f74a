// `ricciquad cones INPUT -o C.json [--size H | --faces N] [--report R.json] [--html/--png]`:
// automatic cones (docs/design.md §4a) as a cone spec to edit and pass back with --cones.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "picture_options.h"
#include "ricciquad/pipeline/place_cones.h"
#include "ricciquad/render/scene_of.h"

namespace rq::cli {

Command add_cones_command(CLI::App& root) {
  struct Options {
    std::string input, out, report;
    double size = 0;
    int faces = 0;
    bool quiet = false;
    PictureOptions pictures;
    AutoConeFlags auto_cones;
    FeatureFlags features;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "cones", "Place cone singularities automatically: the singularities of the smoothest boundary-aligned cross "
               "field, cleaned up at the scale of the target quad size and refined where the flat metric is "
               "stretched. Writes them as a cone spec (for --cones of flatten and quad).");
  app->add_option("INPUT", opt->input, "Mesh file (.obj .off .ply .stl), CAD model (.step .stp .iges .igs .brep .geo) or planar domain spec (.json; its cones are ignored)")
      ->required();
  app->add_option("-o,--output", opt->out,
                  "Output cone spec (.json): vertex indices of the file for a mesh, positions for a domain spec")
      ->required();
  add_size_flags(*app, opt->size, opt->faces);
  app->add_option("--report", opt->report, "JSON report (docs/formats.md), written atomically");
  add_picture_options(*app, opt->pictures, "cones");
  add_auto_cone_flags(*app, opt->auto_cones);
  add_feature_flags(*app, opt->features);
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            PlaceConesOptions options;
            options.size = opt->size;
            options.faces = opt->faces;
            opt->auto_cones.apply(options.auto_cones);
            options.features = opt->features.request();
            options.auto_cones.progress = stderr_progress("cones", opt->quiet);
            const LoadedInput input = load_input(opt->input, options.auto_cones.progress, {opt->size, opt->faces});
            print_warnings("cones", input.warnings.messages);
            const PictureRequest pictures = checked_picture_request(opt->pictures, input.V);
            const PlacedCones placed = place_cones(input, options);
            print_warnings("cones", placed.warnings.messages);
            write_cones_outputs(placed, opt->out, opt->report);
            write_pictures_after([&] { return scene_of(input, placed); }, pictures, {opt->out, opt->report});
            std::cout << "cones: " << placed.cones.spec.cones.size() << " interior, " << placed.cones.spec.corner_list.size()
                      << " boundary corners (field singularities " << placed.cones.field_singularities << ", cancelled pairs "
                      << placed.cones.cancelled_pairs << ", moved " << placed.cones.moved << ", added pairs "
                      << placed.cones.added_pairs << ", log scale spread " << placed.cones.log_scale_spread << ")\n"
                      << "wrote " << opt->out << (opt->report.empty() ? "" : " and " + opt->report) << "\n"
                      << pictures_written_text(pictures);
            return kOk;
          }};
}

}  // namespace rq::cli
