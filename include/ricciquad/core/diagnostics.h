// Warnings and progress messages collected by a stage, without global state (docs/design.md §12).
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace rq {

/// Receives a stage's progress lines; the CLI prints them on stderr unless --quiet.
using ProgressSink = std::function<void(const std::string&)>;

/// Warnings a stage wants the user to see (e.g. "dropped 3 unreferenced vertices").
struct Warnings {
  std::vector<std::string> messages;
  void add(std::string message) { messages.push_back(std::move(message)); }
};

}  // namespace rq
