// Finding and running Chromium (src/render/html_chromium.cpp): PATH lookup, file URLs, child processes.
#include "../../src/viewer/html_chromium.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "ricciquad/core/error.h"
#include "ricciquad/viewer/html_view.h"
#include "test_support.h"

namespace rq {
namespace {

namespace fs = std::filesystem;

TEST(FindChromium, IsEmptyOrAnExecutableNamedChromium) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    EXPECT_FALSE(fs::exists("/usr/bin/chromium"));
    return;
  }
  EXPECT_EQ(fs::path(chromium).filename(), "chromium");
  EXPECT_EQ(::access(chromium.c_str(), X_OK), 0);
}

TEST(FileUrl, IsAbsoluteAndPercentEncoded) {
  EXPECT_EQ(file_url("/tmp/a b/view#1.html"), "file:///tmp/a%20b/view%231.html");
  EXPECT_EQ(file_url("/tmp/x/../y.html"), "file:///tmp/y.html");
  const std::string relative = file_url("view.html");
  EXPECT_EQ(relative.rfind("file:///", 0), 0u);
  EXPECT_EQ(relative.substr(relative.size() - 10), "/view.html");
}

TEST(RunProcess, ReportsExitCodeAndStderr) {
  const std::string dir = test::temp_dir();
  const ProcessOutcome run = run_process({"/bin/sh", "-c", "echo to-out; echo to-err >&2; exit 3"}, dir + "/err.txt", 30);
  EXPECT_FALSE(run.timed_out);
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(run.stderr_tail, "to-err\n");
}

TEST(RunProcess, KeepsOnlyTheTailOfALongStderr) {
  const ProcessOutcome run =
      run_process({"/bin/sh", "-c", "i=0; while [ $i -lt 2000 ]; do echo line-$i >&2; i=$((i+1)); done"},
                  test::temp_dir() + "/err.txt", 30);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_LE(run.stderr_tail.size(), 4000u);
  EXPECT_EQ(run.stderr_tail.rfind("line-", 0), 0u) << "starts at a whole line";
  EXPECT_NE(run.stderr_tail.find("line-1999\n"), std::string::npos);
}

TEST(RunProcess, KillsTheProcessGroupAfterTheTimeLimit) {
  const auto start = std::chrono::steady_clock::now();
  const ProcessOutcome run = run_process({"/bin/sh", "-c", "sleep 30 & sleep 30"}, test::temp_dir() + "/err.txt", 0.3);
  EXPECT_TRUE(run.timed_out);
  EXPECT_EQ(run.exit_code, 128 + SIGKILL);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
}

TEST(RunProcess, AProgramThatCannotStartIsANumericalError) {
  EXPECT_THROW(run_process({"/no/such/program"}, test::temp_dir() + "/err.txt", 5), NumericalError);
}

}  // namespace
}  // namespace rq
