// Quads of a rectangle with a hole through the installed core library; prints the quad count and
// whether the mesh is conforming, which tests/consumer/run.cmake checks.
#include <iostream>

#include "ricciquad/domain/domain.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"

int main() {
  const rq::DomainSpec spec = rq::parse_domain_spec(
      R"({"outer": {"polygon": [[0, 0], [3, 0], [3, 1], [0, 1]]}, "holes": [{"circle": {"center": [1.5, 0.5], "radius": 0.25}}],
          "target_vertices": 800})",
      "consumer");
  const rq::LoadedInput input = rq::load_domain(spec);
  rq::QuadOptions options;
  options.faces = 300;
  const rq::QuadResult result = rq::quad_pipeline(input, rq::cone_spec_for(input, ""), options);
  std::cout << "quads " << result.quads.Q.rows() << " conforming " << result.topology.conforming << "\n";
  return 0;
}
