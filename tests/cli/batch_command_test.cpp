// End-to-end `ricciquad batch`: the arguments reach the Python batch runner (docs/batch.md) unparsed and its
// exit code comes back; an interpreter that cannot run is bad input (exit 3) with what to do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

/// Sets an environment variable for one scope (the CLI inherits it), restoring the earlier value after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(CommandBatch, OneMeshGivesItsQuadMeshAndSummaryRow) {
  const std::string dir = temp_dir(), in = dir + "/in", out = dir + "/out";
  fs::create_directory(in);
  fs::copy_file(shared_mesh("eight.off"), in + "/eight.off");
  const CliResult r = run_cli({"batch", in, out, "--workers", "1", "--faces", "300", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1 mesh: 1 ok; skipped 0 finished earlier\n");

  const std::string csv = read_text(out + "/summary.csv");
  EXPECT_EQ(count_lines_starting(csv, "input,status,message,seconds,quads,"), 1) << csv;
  EXPECT_EQ(count_lines_starting(csv, "eight.off,ok,"), 1) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << "a header and one row: " << csv;
  const nlohmann::json record = nlohmann::json::parse(read_text(out + "/eight.status.json"));
  EXPECT_EQ(record["status"], "ok");
  EXPECT_EQ(count_lines_starting(read_text(out + "/eight.obj"), "f "), record["quads"].get<int>());
  EXPECT_TRUE(fs::exists(out + "/index.html"));
}

TEST(CommandBatch, MissingInputFolderIsBadInput) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"batch", dir + "/nowhere", dir + "/out"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(mentions(r.err, "ricciquad batch: error: INPUT_DIR")) << r.err;
  EXPECT_TRUE(mentions(r.err, "does not exist")) << r.err;
  EXPECT_FALSE(mentions(r.err, "Traceback")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(CommandBatch, HelpIsTheBatchRunnersHelp) {
  const CliResult r = run_cli({"batch", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* option : {"usage: ricciquad batch", "--scheduler", "--workers", "--timeout", "--format"})
    EXPECT_TRUE(mentions(r.out, option)) << option << " in " << r.out;
}

TEST(CommandBatch, InterpreterThatCannotRunIsBadInputNamingTheFix) {
  const std::string dir = temp_dir();
  const ScopedEnv python("RICCIQUAD_PYTHON", dir + "/no-such-python");
  const CliResult r = run_cli({"batch", dir, dir + "/out"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  for (const char* word : {"no-such-python", "scripts/setup", "RICCIQUAD_PYTHON"})
    EXPECT_TRUE(mentions(r.err, word)) << word << " in " << r.err;
}

}  // namespace
}  // namespace rq::test
