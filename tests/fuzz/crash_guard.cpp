// Signal handlers (and the sanitizers' death callback) that save the input being run.
#include "crash_guard.h"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#endif

namespace rq::fuzz {
namespace {

const char* g_input = nullptr;
std::size_t g_input_size = 0;
char g_save_path[4096] = "";
unsigned g_timeout = 0;

void say(const char* text) { (void)!::write(2, text, std::strlen(text)); }

/// Async-signal-safe: writes the current input to its save path and names it on stderr.
void save_current(const char* why) {
  if (!g_input) return;
  const int fd = ::open(g_save_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    for (std::size_t done = 0; done < g_input_size;) {
      const ssize_t n = ::write(fd, g_input + done, g_input_size - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::close(fd);
  }
  say("rq_fuzz: the input ");
  say(why);
  say("; saved as ");
  say(g_save_path);
  say("\n");
  g_input = nullptr;
}

void on_signal(int signal) {
  save_current(signal == SIGALRM ? "hung (over the per-input time limit)" : "killed the process");
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

#if defined(__SANITIZE_ADDRESS__)
void on_sanitizer_death() { save_current("made a sanitizer report"); }
#endif

}  // namespace

void install_crash_guard(unsigned timeout_seconds) {
  g_timeout = timeout_seconds;
  std::signal(SIGALRM, on_signal);
  std::signal(SIGABRT, on_signal);
#if defined(__SANITIZE_ADDRESS__)
  __sanitizer_set_death_callback(on_sanitizer_death);   // the sanitizers report SIGSEGV etc. themselves
#else
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(signal, on_signal);
#endif
}

void guard_input(const std::string& input, const std::string& save_path) {
  std::strncpy(g_save_path, save_path.c_str(), sizeof g_save_path - 1);
  g_input = input.data();
  g_input_size = input.size();
  ::alarm(g_timeout);
}

void unguard_input() {
  ::alarm(0);
  g_input = nullptr;
}

void save_input(const std::string& input, const std::string& path) {
  std::ofstream(path, std::ios::binary).write(input.data(), static_cast<std::streamsize>(input.size()));
}

}  // namespace rq::fuzz
