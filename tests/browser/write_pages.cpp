// Writes what the browser test (html_view.test.mjs) loads: the 3D views of the quad pipeline on
// the paper's double torus with 4 cones (every layer) and its PNG from render_html_png, and on a
// planar square with cones of valence 5 and 3.
//   rq_browser_pages OUT_DIR EXAMPLES_DIR
#include <fstream>
#include <iostream>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/quad.h"
#include "ricciquad/render/scene_of.h"
#include "ricciquad/viewer/html_view.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: rq_browser_pages OUT_DIR EXAMPLES_DIR\n";
    return 2;
  }
  const std::string out = argv[1], examples = argv[2];
  try {
    const rq::LoadedInput input = rq::load_input(examples + "/eight.obj");
    rq::QuadOptions options;
    options.faces = 800;
    const rq::QuadResult result = rq::quad_pipeline(input, rq::read_cone_spec(examples + "/eight-4.cones.json"), options);
    rq::write_html_view(rq::scene_of(result), rq::SceneLayers{}, out + "/eight-4.html");
    rq::render_html_png(out + "/eight-4.html", out + "/eight-4.png", 640, 480);

    std::ofstream(out + "/square.json")
        << R"({"outer": {"polygon": [[0,0],[2,0],[2,2],[0,2]]}, "mesh_size": 0.1,
               "cones": [{"position": [0.6, 1.0], "valence": 5}, {"position": [1.4, 1.0], "valence": 3}]})";
    const rq::LoadedInput square = rq::load_input(out + "/square.json");
    rq::write_html_view(rq::scene_of(rq::quad_pipeline(square, square.cones)), rq::SceneLayers{}, out + "/square.html");
  } catch (const rq::Error& e) {
    std::cerr << "rq_browser_pages: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
