// Atomic file writes: a temporary file in the target's folder, renamed onto the target on success.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"

namespace rq {

namespace {

namespace fs = std::filesystem;

/// A name next to `target` that no other write of this process or another one uses.
fs::path temporary_name(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(counter++));
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target = fs::absolute(fs::path(path));
  const fs::path folder = target.parent_path();
  std::error_code error;
  if (target.filename().empty())
    throw InputError("cannot write " + path + ": the path names a folder, not a file");
  if (!fs::is_directory(folder, error))
    throw InputError("cannot write " + path + ": folder " + folder.string() +
                     " does not exist (create it first)");
  if (fs::is_directory(target, error))
    throw InputError("cannot write " + path + ": a folder of that name exists");
  const fs::path temporary = temporary_name(target);
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError("cannot write " + path + ": folder " + folder.string() +
                     " is not writable (check its permissions)");
  try {
    write(out);
    out.flush();
    if (!out) throw InputError("cannot write " + path + ": writing failed (is the disk full?)");
    out.close();
    if (out.fail()) throw InputError("cannot write " + path + ": closing the file failed (is the disk full?)");
    fs::rename(temporary, target, error);
    if (error) throw InputError("cannot write " + path + ": " + error.message());
  } catch (...) {
    if (out.is_open()) out.close();
    fs::remove(temporary, error);
    throw;
  }
}

}  // namespace rq
