// Test helpers for RoboViz drawing: a UDP socket on 127.0.0.1 standing for
// the viewer, and a decoder of the drawing commands (the layouts of
// rvdraw.h, as RoboViz reads them), so tests check what a viewer would see.
#pragma once

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace ka::simspark::testing {

// Bound on an ephemeral loopback port; receives datagrams with bounded waits.
class UdpViewer {
 public:
  UdpViewer() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    // room for a whole run's drawing while the test does not read
    int buf = 4 << 20;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ok_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~UdpViewer() {
    if (fd_ >= 0) ::close(fd_);
  }
  UdpViewer(const UdpViewer&) = delete;
  UdpViewer& operator=(const UdpViewer&) = delete;

  bool ok() const { return ok_; }
  int port() const { return port_; }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

  // Every datagram that arrives until `max` of them came or nothing came for
  // `quiet_ms` (once at least one came) or `max_wait_ms` passed in all.
  std::vector<std::string> Receive(std::size_t max, int quiet_ms, int max_wait_ms) {
    std::vector<std::string> out;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(max_wait_ms);
    char buf[65536];
    while (out.size() < max) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()).count();
      if (left <= 0) break;
      pollfd p{fd_, POLLIN, 0};
      const int wait = out.empty() ? static_cast<int>(left) : std::min<int>(quiet_ms, static_cast<int>(left));
      if (::poll(&p, 1, wait) <= 0) break;
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n < 0) break;
      out.emplace_back(buf, static_cast<std::size_t>(n));
    }
    return out;
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  bool ok_ = false;
};

// One decoded drawing command.
struct RvCommand {
  int type = -1, subtype = -1;
  std::vector<double> floats;  // the shape's numbers in order
  std::string set;             // the set it belongs to (or swaps)
  std::string text;            // an annotation's text
};

// The commands of one datagram in order; `ok` false when a command does not
// fit its layout (a truncated or unknown command).
inline std::vector<RvCommand> DecodeRvDatagram(const std::string& d, bool* ok) {
  std::vector<RvCommand> out;
  std::size_t i = 0;
  *ok = true;
  const auto name = [&](std::string* s) {
    const std::size_t nul = d.find('\0', i);
    if (nul == std::string::npos) return false;
    *s = d.substr(i, nul - i);
    i = nul + 1;
    return true;
  };
  const auto floats = [&](RvCommand* c, std::size_t n) {
    if (i + 6 * n > d.size()) return false;
    for (std::size_t k = 0; k < n; ++k, i += 6) c->floats.push_back(std::strtod(d.substr(i, 6).c_str(), nullptr));
    return true;
  };
  const auto skip = [&](std::size_t n) {
    if (i + n > d.size()) return false;
    i += n;
    return true;
  };
  while (i < d.size()) {
    if (i + 2 > d.size()) return *ok = false, out;
    RvCommand c;
    c.type = static_cast<std::uint8_t>(d[i]);
    c.subtype = static_cast<std::uint8_t>(d[i + 1]);
    i += 2;
    bool good = false;
    if (c.type == 0 && c.subtype == 0) {
      good = name(&c.set);
    } else if (c.type == 1 && (c.subtype == 0 || c.subtype == 2 || c.subtype == 3)) {
      good = floats(&c, 4) && skip(3) && name(&c.set);
    } else if (c.type == 1 && c.subtype == 1) {
      good = floats(&c, 7) && skip(3) && name(&c.set);
    } else if (c.type == 1 && c.subtype == 4) {
      const std::size_t n = i < d.size() ? static_cast<std::uint8_t>(d[i]) : 0;
      good = skip(5) && floats(&c, 3 * n) && name(&c.set);
    } else if (c.type == 2 && c.subtype == 0) {
      good = floats(&c, 3) && skip(3) && name(&c.text) && name(&c.set);
    }
    if (!good) return *ok = false, out;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ka::simspark::testing
