// End-to-end: usage errors, help and exit codes common to every command (app/cli_common.cpp, app/main.cpp).
#include <gtest/gtest.h>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

const std::vector<std::string> kCommands = {"info", "domain", "refine", "flatten", "demo"};

TEST(CliCommon, NoCommandIsAUsageError) {
  const CliResult r = run_cli({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(mentions(r.err, "ricciquad: error:")) << r.err;
  EXPECT_TRUE(mentions(r.err, "usage")) << r.err;
}

TEST(CliCommon, UnknownCommandIsAUsageError) {
  const CliResult r = run_cli({"flattn"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(mentions(r.err, "flattn")) << r.err;
}

TEST(CliCommon, EveryCommandHasHelp) {
  for (const std::string& command : kCommands) {
    const CliResult r = run_cli({command, "--help"});
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_TRUE(mentions(r.out, "usage: ricciquad " + command)) << command << ": " << r.out;
    EXPECT_TRUE(mentions(r.out, "--quiet")) << command;
  }
}

TEST(CliCommon, UnknownOptionGivesExit2WithTheCommandsUsage) {
  for (const std::string& command : kCommands) {
    const CliResult r = run_cli({command, "--no-such-option"});
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_TRUE(mentions(r.err, "ricciquad " + command + ": error:")) << r.err;
    EXPECT_TRUE(mentions(r.err, "--no-such-option")) << r.err;
    EXPECT_TRUE(mentions(r.err, "usage: ricciquad " + command)) << r.err;
  }
}

TEST(CliCommon, MissingRequiredArgumentIsAUsageError) {
  EXPECT_EQ(run_cli({"info"}).exit_code, 2);
  EXPECT_EQ(run_cli({"domain", "spec.json"}).exit_code, 2);   // no -o
  EXPECT_EQ(run_cli({"refine", "mesh.obj"}).exit_code, 2);
  EXPECT_EQ(run_cli({"flatten", "mesh.obj"}).exit_code, 2);
}

TEST(CliCommon, BadInputIsExit3WithOneErrorLine) {
  const CliResult r = run_cli({"info", "/nonexistent/folder/mesh.obj"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(count_lines_starting(r.err, "ricciquad info: error: "), 1) << r.err;
  EXPECT_TRUE(mentions(r.err, "/nonexistent/folder/mesh.obj")) << r.err;
}

TEST(CliCommon, VersionFlag) {
  const CliResult r = run_cli({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(mentions(r.out, "ricciquad 0.1.0")) << r.out;
}

}  // namespace
}  // namespace rq::test
