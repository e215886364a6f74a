// Atomic writes: success replaces the target; any failure leaves neither target nor temp file.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"
#include "test_support.h"

namespace rq {
namespace {

namespace fs = std::filesystem;

int entries_in(const std::string& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(WriteFileAtomically, WritesAndReplaces) {
  const std::string dir = test::temp_dir(), path = dir + "/out.txt";
  write_file_atomically(path, [](std::ostream& out) { out << "first"; });
  EXPECT_EQ(test::read_text(path), "first");
  write_file_atomically(path, [](std::ostream& out) { out << "second"; });
  EXPECT_EQ(test::read_text(path), "second");
  EXPECT_EQ(entries_in(dir), 1);
}

TEST(WriteFileAtomically, RelativePathInTheWorkingFolder) {
  const std::string dir = test::temp_dir();
  const fs::path previous = fs::current_path();
  fs::current_path(dir);
  write_file_atomically("plain.txt", [](std::ostream& out) { out << "x"; });
  fs::current_path(previous);
  EXPECT_EQ(test::read_text(dir + "/plain.txt"), "x");
}

TEST(WriteFileAtomically, FailingCallbackLeavesNothingAndRethrows) {
  const std::string dir = test::temp_dir(), path = dir + "/out.txt";
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "half a file";
                                       throw std::runtime_error("boom");
                                     }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(entries_in(dir), 0);
}

TEST(WriteFileAtomically, FailureKeepsThePreviousFile) {
  const std::string dir = test::temp_dir(), path = dir + "/out.txt";
  test::write_text(path, "old");
  EXPECT_THROW(write_file_atomically(path, [](std::ostream&) { throw NumericalError("no"); }), NumericalError);
  EXPECT_EQ(test::read_text(path), "old");
  EXPECT_EQ(entries_in(dir), 1);
}

TEST(WriteFileAtomically, MissingFolderIsAnInputErrorNamingIt) {
  const std::string dir = test::temp_dir(), path = dir + "/no/such/out.txt";
  try {
    write_file_atomically(path, [](std::ostream& out) { out << "x"; });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + path + ": folder " + dir + "/no/such does not exist (create it first)");
  }
  EXPECT_EQ(entries_in(dir), 0);
}

TEST(WriteFileAtomically, TargetThatIsAFolderIsAnInputError) {
  const std::string dir = test::temp_dir();
  fs::create_directories(dir + "/taken");
  EXPECT_THROW(write_file_atomically(dir + "/taken", [](std::ostream& out) { out << "x"; }), InputError);
  EXPECT_THROW(write_file_atomically(dir + "/", [](std::ostream& out) { out << "x"; }), InputError);
  EXPECT_EQ(entries_in(dir), 1);
}

TEST(WriteFileAtomically, UnwritableFolderIsAnInputError) {
  // Nobody, not even root, can create files in /proc.
  try {
    write_file_atomically("/proc/rq-out.txt", [](std::ostream& out) { out << "x"; });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write /proc/rq-out.txt: folder /proc is not writable (check its permissions)");
  }
  EXPECT_FALSE(fs::exists("/proc/rq-out.txt"));
}

}  // namespace
}  // namespace rq
