// Writes examples/bracket.step from examples/bracket.geo with the Gmsh library ricciquad links
// (OpenCASCADE's STEP writer), deterministically: the writer's time stamp in the header is
// replaced by a fixed one. Run by scripts/export-cad-example.
#include <gmsh.h>

#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: export_cad_example MODEL.geo OUT.step\n";
    return 2;
  }
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(argv[1]);
  gmsh::write(argv[2]);
  std::string error;
  gmsh::logger::getLastError(error);
  gmsh::finalize();
  if (!error.empty()) {
    std::cerr << "export_cad_example: " << error << "\n";
    return 1;
  }
  std::stringstream text;
  text << std::ifstream(argv[2]).rdbuf();
  const std::string fixed = std::regex_replace(text.str(), std::regex("'[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:]{8}'"),
                                               "'2000-01-01T00:00:00'");
  std::ofstream(argv[2]) << fixed;
  return 0;
}
