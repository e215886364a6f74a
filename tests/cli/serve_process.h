// `ricciquad serve` in a child process for the end-to-end tests (header-only; not a test file).
#pragma once
#include <cstdio>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

// After Eigen (the includer's cli_fixtures.h): the system headers httplib pulls in define macros that
// clash with Eigen's names.
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace rq::test {

/// `ricciquad serve ARGS --port 0` in a child; its URL read from the line it prints; killed at the end.
class ServeProcess {
 public:
  explicit ServeProcess(std::vector<std::string> args) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe failed");
    args.insert(args.begin(), {RQ_CLI, "serve"});
    args.insert(args.end(), {"--port", "0", "--quiet"});
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      close(out[0]);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    stdout_ = fdopen(out[0], "r");
    char line[512];
    if (std::fgets(line, sizeof line, stdout_)) first_line_ = line;
    std::smatch m;
    if (std::regex_search(first_line_, m, std::regex("http://([0-9.]+):([0-9]+)/"))) {
      host_ = m[1];
      port_ = std::stoi(m[2]);
    }
  }
  ~ServeProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
    if (stdout_) std::fclose(stdout_);
  }
  /// Whether the child is still running.
  bool alive() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }
  const std::string& first_line() const { return first_line_; }
  /// A client of the server (120 s read timeout).
  httplib::Client client() const {
    httplib::Client c(host_, port_);
    c.set_read_timeout(120, 0);
    return c;
  }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  const std::string& host() const { return host_; }

 private:
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  std::string first_line_, host_;
  int port_ = 0;
};

}  // namespace rq::test
