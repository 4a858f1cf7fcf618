// Test helper: a private real rcssserver3d for the live tests (they skip,
// saying so, when none is installed).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io.h"
#include "live/session.h"

namespace ka::exp::testing {

// A real rcssserver3d, started by scripts/rcssserver3d.sh (the one on PATH
// or in /opt/rcssserver3d) in agent sync mode with real-time off, on free
// ports, single-threaded, under a private HOME; stopped by SIGKILL (it
// ignores SIGTERM) whatever the test's outcome.
class RealServer {
 public:
  explicit RealServer(const std::string& home) : home_(home) {
    std::filesystem::create_directories(home);
    const std::string cmd =
        "bash '" KA_SOURCE_DIR "/scripts/rcssserver3d.sh' start --sync --home '" + home + "' 2> '" + home + "/start.err'";
    FILE* f = ::popen(cmd.c_str(), "r");
    if (f == nullptr) return;
    char line[256] = {};
    const bool got = std::fgets(line, sizeof line, f) != nullptr;
    status_ = ::pclose(f);
    if (got) std::sscanf(line, "%d %d %d", &pid_, &agent_port_, &monitor_port_);
  }
  ~RealServer() {
    if (pid_ > 0) (void)std::system(("bash '" KA_SOURCE_DIR "/scripts/rcssserver3d.sh' stop " + std::to_string(pid_)).c_str());
    std::filesystem::remove_all(home_);
  }
  bool running() const { return pid_ > 0 && agent_port_ > 0 && monitor_port_ > 0; }
  // 2 from the script: no server installed
  bool not_installed() const { return WIFEXITED(status_) && WEXITSTATUS(status_) == 2; }
  std::string error() const {
    auto e = ReadFile(home_ + "/start.err");
    return e.ok() ? *e : std::string("no message");
  }
  int agent_port() const { return agent_port_; }
  int monitor_port() const { return monitor_port_; }

 private:
  std::string home_;
  int pid_ = -1, agent_port_ = 0, monitor_port_ = 0, status_ = -1;
};

inline live::ServerOptions RealServerOptions(const RealServer& srv) {
  live::ServerOptions o;
  o.agent_port = srv.agent_port();
  o.monitor_port = srv.monitor_port();
  o.sync = true;
  o.timeout_s = 20;
  return o;
}

}  // namespace ka::exp::testing
