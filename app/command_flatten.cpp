// `ricciquad flatten INPUT [--cones C.json] -o OUT.obj [--report R.json] [--remesh [--remesh-length L]]
// [--svg S] [--png P] [--draw L]`: the flat cone metric (docs/design.md §1) and its pictures (§11).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "picture_options.h"
#include "ricciquad/pipeline/flatten.h"
#include "ricciquad/pipeline/report.h"
#include "ricciquad/render/scene_of.h"

namespace rq::cli {

Command add_flatten_command(CLI::App& root) {
  struct Options {
    std::string input, cones, out, report, layout = "seamless";
    bool quiet = false;
    PictureOptions pictures;
    AutoConeFlags auto_cones;
    RemeshFlags remesh;
    FeatureFlags features;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "flatten", "Compute the flat cone metric with the prescribed cones by discrete Ricci flow, cut the surface "
                 "to a disk, lay it out and measure its holonomy. Writes the mesh with per-corner uv.");
  app->add_option("INPUT", opt->input, "Mesh file (.obj .off .ply .stl), CAD model (.step .stp .iges .igs .brep .geo) or planar domain spec with its cones (.json)")
      ->required();
  app->add_option("--cones", opt->cones, kConesOptionHelp);
  app->add_option("-o,--output", opt->out, "Output OBJ with per-corner uv (full precision), written atomically")
      ->required();
  app->add_option("--report", opt->report, "JSON report (docs/formats.md), written atomically");
  app->add_option("--layout", opt->layout,
                  "Layout: seamless (quarter-turn transitions, axis-aligned boundaries: the conformal structure "
                  "deformation) or ricci (the pure Ricci-flow layout)")
      ->check(CLI::IsMember({"seamless", "ricci"}))
      ->capture_default_str();
  add_picture_options(*app, opt->pictures, "checkerboard,cones");
  add_auto_cone_flags(*app, opt->auto_cones);
  add_feature_flags(*app, opt->features);
  add_remesh_flags(*app, opt->remesh, "the mean edge length of the input");
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            FlattenOptions options;
            options.layout = opt->layout;
            options.progress = stderr_progress("flatten", opt->quiet);
            opt->auto_cones.apply(options.auto_cones);
            options.remesh = opt->remesh.request();
            options.features = opt->features.request();
            const LoadedInput input = load_input(opt->input, options.progress);
            print_warnings("flatten", input.warnings.messages);   // before a later stage may fail
            const PictureRequest pictures = checked_picture_request(opt->pictures, input.V);
            const FlattenResult result = flatten(input, cone_spec_for(input, opt->cones), options);
            write_flatten_outputs(result, opt->out, opt->report);
            write_pictures_after([&] { return scene_of(result); }, pictures, {opt->out, opt->report});
            std::cout << flatten_summary_text(result) << "wrote " << opt->out
                      << (opt->report.empty() ? "" : " and " + opt->report) << "\n"
                      << pictures_written_text(pictures);
            return kOk;
          }};
}

}  // namespace rq::cli
