// Keeps the fuzz input under test recoverable when it crashes or hangs the driver.
#pragma once
#include <string>

namespace rq::fuzz {

/// Installs handlers that, when the process dies on the current input (abort, a crash outside
/// the sanitizers, a sanitizer report, or more than `timeout_seconds` on one input), write that
/// input to its save path and name it on stderr before the process ends by the same signal.
void install_crash_guard(unsigned timeout_seconds);

/// Declares the input about to run and where to save it should it kill the process; starts the
/// per-input timer. `input` must stay alive until the next call.
void guard_input(const std::string& input, const std::string& save_path);

/// Stops the per-input timer.
void unguard_input();

/// Writes `input` to `path` (for inputs that failed without killing the process).
void save_input(const std::string& input, const std::string& path);

}  // namespace rq::fuzz
