// `ricciquad demo`: triangulate the default domain, report its info, make its quad mesh.
#include "ricciquad/viewer/demo.h"

#include <filesystem>
#include <ostream>

#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/pipeline/default_domain.h"
#include "ricciquad/viewer/pictures.h"
#include "ricciquad/render/scene_of.h"

namespace rq {

DemoMesh demo_mesh(const std::string& dir, const ProgressSink& progress) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("demo: cannot create the folder " + dir + " (" + ec.message() + "); pass --out a writable folder");
  const std::filesystem::path base = std::filesystem::path(dir) / "rect-holes-4";
  DemoMesh demo;
  demo.spec_path = base.string() + ".json";
  demo.mesh_path = base.string() + ".obj";
  demo.flat_path = base.string() + ".flat.obj";
  demo.quad_path = base.string() + ".quad.obj";
  demo.skeleton_path = base.string() + ".skeleton.obj";
  demo.report_path = base.string() + ".report.json";
  demo.svg_path = base.string() + ".svg";
  demo.png_path = base.string() + ".png";
  demo.html_path = base.string() + ".html";
  write_file_atomically(demo.spec_path, [](std::ostream& out) { out << default_domain_json(); });
  if (progress) progress("domain: triangulating the rectangle with two holes");
  demo.input = load_domain(default_domain_spec(), progress);
  write_mesh(demo.mesh_path, demo.input.V, demo.input.F);
  demo.info = mesh_info(demo.input.V, demo.input.F);
  return demo;
}

QuadResult demo_quad(const DemoMesh& demo, const ProgressSink& progress) {
  QuadOptions options;
  options.flatten.progress = progress;
  QuadResult result = quad_pipeline(demo.input, demo.input.cones, options);
  write_quad_outputs(result, demo.quad_path, demo.report_path, demo.skeleton_path);
  write_obj_with_uv(demo.flat_path, result.flat.V, result.flat.F, result.flat.uv);
  if (progress) progress("pictures: " + demo.svg_path + ", " + demo.png_path + ", " + demo.html_path);
  PictureRequest pictures;
  pictures.svg = demo.svg_path;
  pictures.png = demo.png_path;
  pictures.html = demo.html_path;
  pictures.layers.checkerboard = false;   // the quads show the map
  write_pictures(scene_of(result), pictures);
  return result;
}

}  // namespace rq
