// The PNG of the 3D view: a screenshot of the page by headless Chromium with software WebGL.
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "html_chromium.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/viewer/html_view.h"

namespace rq {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxPixels = 8192;               // per side
constexpr int kVirtualTimeMilliseconds = 10000;   // page time to load and draw before the shot
constexpr double kTimeoutSeconds = 180;        // wall clock for the whole Chromium run

/// A fresh folder for Chromium's profile, log and screenshot, removed on destruction.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "ricciquad-chromium-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw NumericalError("cannot create a temporary folder for Chromium in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string size_text(int width, int height) { return std::to_string(width) + "×" + std::to_string(height); }

}  // namespace

void render_html_png(const std::string& html_path, const std::string& png_path, int width, int height) {
  render_html_png(html_path, png_path, width, height, find_chromium());
}

void render_html_png(const std::string& html_path, const std::string& png_path, int width, int height,
                     const std::string& chromium) {
  if (width < 1 || height < 1 || width > kMaxPixels || height > kMaxPixels)
    throw InputError("PNG of the 3D view: size " + size_text(width, height) + " is out of range; use 1.." +
                     std::to_string(kMaxPixels) + " pixels per side");
  std::error_code error;
  if (!fs::is_regular_file(html_path, error))
    throw InputError("PNG of the 3D view: page " + html_path + " does not exist; write it first (write_html_view)");
  if (chromium.empty() || ::access(chromium.c_str(), X_OK) != 0)
    throw InputError("a PNG of a surface needs Debian's chromium (apt install chromium)" +
                     (chromium.empty() ? std::string() : ", not found at " + chromium) +
                     "; the HTML view was written to " + html_path);

  const ScratchFolder scratch;
  const std::string shot = scratch / "shot.png";
  const ProcessOutcome run = run_process(
      {chromium, "--headless", "--disable-gpu", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
       "--hide-scrollbars", "--mute-audio", "--no-first-run", "--no-default-browser-check",
       "--force-device-scale-factor=1", "--user-data-dir=" + scratch / "profile", "--screenshot=" + shot,
       "--window-size=" + std::to_string(width) + "," + std::to_string(height),
       "--virtual-time-budget=" + std::to_string(kVirtualTimeMilliseconds), file_url(html_path)},
      scratch / "stderr.txt", kTimeoutSeconds);
  const std::string what = "PNG of the 3D view: " + chromium;
  if (run.timed_out)
    throw NumericalError(what + " did not finish within " + std::to_string(static_cast<int>(kTimeoutSeconds)) +
                         " s; its stderr:\n" + run.stderr_tail);
  if (run.exit_code != 0)
    throw NumericalError(what + " failed (exit code " + std::to_string(run.exit_code) + "); its stderr:\n" +
                         run.stderr_tail);
  const std::optional<PngSize> size = png_size(shot);
  if (!size)
    throw NumericalError(what + " wrote no PNG screenshot; its stderr:\n" + run.stderr_tail);
  if (size->width != width || size->height != height)
    throw NumericalError(what + " wrote a " + size_text(size->width, size->height) + " screenshot, " +
                         size_text(width, height) + " was asked for");
  const std::string bytes = read_bytes(shot);
  write_file_atomically(png_path, [&](std::ostream& out) { out << bytes; });
}

}  // namespace rq
