// Sends RoboViz drawing datagrams (rvdraw.h) over UDP to a running viewer.
//
// The socket is connected and non-blocking and every failure to send is
// only counted: a viewer that is not running (ECONNREFUSED after an ICMP
// port unreachable) or cannot keep up (EAGAIN) must never stop or slow the
// agent that draws. Only bad input -- an unparsable HOST[:PORT] or a host
// that does not resolve -- is an error, reported before anything runs.
#pragma once

#include <string>
#include <vector>

#include "core/status.h"

namespace ka::simspark {

// "HOST" or "HOST:PORT" split, the port kRvDrawPort when not given.
struct RvDrawTarget {
  std::string host;
  int port = 0;
};
Result<RvDrawTarget> ParseRvDrawTarget(const std::string& host_port);

class RvDrawSender {
 public:
  RvDrawSender() = default;
  ~RvDrawSender();
  RvDrawSender(RvDrawSender&& o) noexcept;
  RvDrawSender& operator=(RvDrawSender&& o) noexcept;
  RvDrawSender(const RvDrawSender&) = delete;
  RvDrawSender& operator=(const RvDrawSender&) = delete;

  // Resolves HOST (IPv4) and connects a UDP socket to it; errors name
  // `--draw` and the bad part.
  static Result<RvDrawSender> Open(const std::string& host_port);

  // One datagram each; never blocks, never fails (drops are counted).
  void Send(const std::vector<std::string>& datagrams);

  bool is_open() const { return fd_ >= 0; }
  const std::string& peer() const { return peer_; }  // "127.0.0.1:32769"
  long long sent() const { return sent_; }
  long long dropped() const { return dropped_; }
  void Close();

 private:
  int fd_ = -1;
  std::string peer_;
  long long sent_ = 0, dropped_ = 0;
};

}  // namespace ka::simspark
