// Wall time of consecutive pipeline stages (private to src/pipeline).
#pragma once
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace rq {

/// Records the wall time of consecutive stages.
class StageClock {
 public:
  explicit StageClock(std::vector<std::pair<std::string, double>>& out) : out_(out) {}
  /// Appends (stage, seconds since the previous stage ended or the clock started), or adds the
  /// seconds to the stage's entry when it ran before (a stage repeated, as on a density raise).
  void done(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    for (auto& [name, s] : out_)
      if (name == stage) {
        s += seconds;
        return;
      }
    out_.emplace_back(stage, seconds);
  }
  /// Seconds since the clock started.
  double total() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::vector<std::pair<std::string, double>>& out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

}  // namespace rq
