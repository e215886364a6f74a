// Gmsh's process-global state, shared by the domain triangulation and the CAD reader (docs/design.md §2).
#pragma once
#include <mutex>
#include <string>

namespace rq {

/// Gmsh's global state for the duration of one use: serialized by a process-wide mutex,
/// silent, one thread, errors recorded rather than thrown (General.AbortOnError 1), and
/// finalized on destruction, so a failed step never leaves a model behind for the next user.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
};

/// Gmsh's last recorded error, or "" when there is none.
std::string gmsh_error();

/// Runs `step` (Gmsh calls, inside a GmshSession) and returns what went wrong: the message of
/// an error Gmsh recorded or threw, "" when the step succeeded.
template <class Step>
std::string gmsh_failure(Step step) {
  try {
    step();
    return gmsh_error();
  } catch (...) {
    const std::string message = gmsh_error();
    return message.empty() ? "no message from Gmsh" : message;
  }
}

}  // namespace rq
