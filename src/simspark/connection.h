// A TCP connection to rcssserver3d (agent port 3100 or monitor port 3200)
// speaking the length-prefixed framing of framing.h. Every failure is a
// Status with one line that names what happened: no server listening, the
// server closing the connection, a timeout, an oversized length prefix.
#pragma once

#include <string>
#include <string_view>

#include "core/status.h"
#include "simspark/framing.h"

namespace ka::simspark {

class Connection {
 public:
  Connection() = default;
  ~Connection();
  Connection(Connection&& o) noexcept;
  Connection& operator=(Connection&& o) noexcept;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Connects within `timeout_s`. `what` names the peer in messages
  // ("agent port", "monitor port").
  static Result<Connection> Open(const std::string& host, int port, double timeout_s, std::string_view what,
                                 std::uint32_t max_frame = FrameDecoder::kDefaultMaxLength);

  // Sends one framed message (the whole of it, or an error).
  Status Send(std::string_view payload);

  // The next message, waiting at most `timeout_s`. The view stays valid
  // until the next call on this connection.
  Result<std::string_view> Receive(double timeout_s);

  // Non-blocking: reads what the socket has now (call after poll() said it
  // is readable). An error when the peer closed or the stream is broken.
  Status ReadAvailable();
  // A buffered message, if one is complete (no socket access).
  Result<bool> NextBuffered(std::string_view* payload);

  int fd() const { return fd_; }
  bool is_open() const { return fd_ >= 0; }
  void Close();
  const std::string& peer() const { return peer_; }

 private:
  int fd_ = -1;
  std::string peer_;  // "monitor port 127.0.0.1:3200"
  FrameDecoder decoder_;
};

// Waits until one of the connections has data or `timeout_s` passes;
// returns the number of readable ones (0 on timeout).
Result<int> WaitReadable(Connection* const* conns, int n, double timeout_s, bool* readable);

}  // namespace ka::simspark
