// Running headless Chromium as a child process (private to src/render).
#pragma once
#include <string>
#include <vector>

namespace rq {

/// How a child process ended.
struct ProcessOutcome {
  bool timed_out = false;   // killed (with its process group) after the time limit
  int exit_code = -1;       // exit status, or 128 + signal number when a signal ended it
  std::string stderr_tail;  // the last few kilobytes it wrote on stderr
};

/// Runs `argv` (argv[0] an executable path) in its own process group with stdin and stdout on
/// /dev/null and stderr captured through `stderr_path`; the group is killed after
/// `timeout_seconds`. Throws NumericalError when the process cannot be started.
ProcessOutcome run_process(const std::vector<std::string>& argv, const std::string& stderr_path, double timeout_seconds);

/// A file:// URL of a local path (made absolute), percent-encoding all but unreserved characters and '/'.
std::string file_url(const std::string& path);

}  // namespace rq
