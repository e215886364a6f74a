// `ricciquad quad INPUT [--cones C.json] -o QUAD.obj [--size H | --faces N] [--report R.json]
// [--skeleton S.obj] [--remesh [--remesh-length L]] [--svg S] [--png P] [--draw L]`: the conforming quad
// mesh (docs/design.md §1) and its pictures (§11).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "picture_options.h"
#include "ricciquad/pipeline/quad.h"
#include "ricciquad/pipeline/report.h"
#include "ricciquad/render/scene_of.h"

namespace rq::cli {

Command add_quad_command(CLI::App& root) {
  struct Options {
    std::string input, cones, out, report, skeleton;
    double size = 0;
    int faces = 0;
    bool quiet = false;
    PictureOptions pictures;
    AutoConeFlags auto_cones;
    RemeshFlags remesh;
    FeatureFlags features;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "quad", "Generate a conforming quad mesh: flatten with the prescribed cones (seamless layout), trace the "
              "separatrices into a skeleton of rectangles, give every arc an integer length (integer program) "
              "and subdivide every patch into a grid of quads on the input surface.");
  app->add_option("INPUT", opt->input, "Mesh file (.obj .off .ply .stl), CAD model (.step .stp .iges .igs .brep .geo) or planar domain spec with its cones (.json)")
      ->required();
  app->add_option("--cones", opt->cones, kConesOptionHelp);
  app->add_option("-o,--output", opt->out,
                  "Output quad mesh (.obj .off .ply, or .msh .vtk .vtu .inp with named boundary groups), "
                  "written atomically")
      ->required();
  add_size_flags(*app, opt->size, opt->faces);
  app->add_option("--report", opt->report, "JSON report (docs/formats.md), written atomically");
  app->add_option("--skeleton", opt->skeleton, "Skeleton separatrices as OBJ polylines, written atomically");
  add_picture_options(*app, opt->pictures, "quads,skeleton,cones");
  add_auto_cone_flags(*app, opt->auto_cones);
  add_feature_flags(*app, opt->features);
  add_remesh_flags(*app, opt->remesh, "half the target quad edge");
  add_quiet_flag(*app, opt->quiet);
  return {app, [opt] {
            QuadOptions options;
            options.size = opt->size;
            options.faces = opt->faces;
            options.flatten.progress = stderr_progress("quad", opt->quiet);
            opt->auto_cones.apply(options.flatten.auto_cones);
            options.flatten.remesh = opt->remesh.request();
            options.flatten.features = opt->features.request();
            const LoadedInput input = load_input(opt->input, options.flatten.progress, {opt->size, opt->faces});
            print_warnings("quad", input.warnings.messages);   // before a later stage may fail
            const PictureRequest pictures = checked_picture_request(opt->pictures, input.V);
            const QuadResult result = quad_pipeline(input, cone_spec_for(input, opt->cones), options);
            print_warnings("quad", result.warnings.messages);
            write_quad_outputs(result, opt->out, opt->report, opt->skeleton);
            write_pictures_after([&] { return scene_of(result); }, pictures, {opt->out, opt->report, opt->skeleton});
            std::cout << quad_summary_text(result) << "wrote " << opt->out
                      << (opt->skeleton.empty() ? "" : ", " + opt->skeleton)
                      << (opt->report.empty() ? "" : ", " + opt->report) << "\n"
                      << pictures_written_text(pictures);
            return kOk;
          }};
}

}  // namespace rq::cli
