// Gmsh's process-global state: one user at a time, silent, finalized after each use.
#include "gmsh_session.h"

#include <gmsh.h>

namespace rq {
namespace {

std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

GmshSession::GmshSession() : lock_(gmsh_mutex()) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  // Gmsh meshes surfaces inside OpenMP regions, where a thrown exception terminates the process:
  // let it abort meshing and record the error instead, and read the error after each step.
  gmsh::option::setNumber("General.AbortOnError", 1);
}

GmshSession::~GmshSession() { gmsh::finalize(); }

std::string gmsh_error() {
  std::string message;
  try {
    gmsh::logger::getLastError(message);
  } catch (...) {
    message = "unknown Gmsh error";
  }
  return message;
}

}  // namespace rq
