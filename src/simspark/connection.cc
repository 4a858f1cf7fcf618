#include "simspark/connection.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace ka::simspark {

namespace {

int ToMillis(double s) {
  if (!(s > 0)) return 0;
  return static_cast<int>(std::min(std::ceil(s * 1000.0), 2.0e9));
}

double Now() {
  using C = std::chrono::steady_clock;
  return std::chrono::duration<double>(C::now().time_since_epoch()).count();
}

std::string SecondsText(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

Connection::~Connection() { Close(); }

Connection::Connection(Connection&& o) noexcept
    : fd_(o.fd_), peer_(std::move(o.peer_)), decoder_(std::move(o.decoder_)) {
  o.fd_ = -1;
}

Connection& Connection::operator=(Connection&& o) noexcept {
  if (this != &o) {
    Close();
    fd_ = o.fd_;
    peer_ = std::move(o.peer_);
    decoder_ = std::move(o.decoder_);
    o.fd_ = -1;
  }
  return *this;
}

void Connection::Close() {
  // a graceful close: FIN after what was sent, then read and drop what the
  // peer still sends for a moment, so that closing with unread data does not
  // reset the connection and make the peer lose our last messages
  if (fd_ >= 0) {
    ::shutdown(fd_, SHUT_WR);
    char buf[4096];
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (std::chrono::steady_clock::now() < end) {
      pollfd q{fd_, POLLIN, 0};
      if (::poll(&q, 1, 20) <= 0) break;  // 20 ms of silence: nothing more is coming
      if (::recv(fd_, buf, sizeof buf, 0) <= 0) break;
    }
    ::close(fd_);
  }
  fd_ = -1;
}

Result<Connection> Connection::Open(const std::string& host, int port, double timeout_s, std::string_view what,
                                    std::uint32_t max_frame) {
  const std::string peer = std::string(what) + " " + host + ":" + std::to_string(port);
  if (port <= 0 || port > 65535) return Status::Error("bad port number for " + peer);
  // resolve
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const std::string port_text = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), port_text.c_str(), &hints, &res); rc != 0 || res == nullptr)
    return Status::Error("cannot resolve host for " + peer + ": " + ::gai_strerror(rc));
  std::string last_error = "no address";
  Connection c;
  c.peer_ = peer;
  c.decoder_ = FrameDecoder(max_frame);
  const double deadline = Now() + timeout_s;
  for (addrinfo* ai = res; ai != nullptr; ai = ai->ai_next) {
    // a non-blocking connect bounded by the timeout
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, ai->ai_protocol);
    if (fd < 0) {
      last_error = std::strerror(errno);
      continue;
    }
    int rc = ::connect(fd, ai->ai_addr, ai->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = ::poll(&p, 1, ToMillis(deadline - Now()));
      if (rc == 0) {
        ::close(fd);
        last_error = "timed out after " + SecondsText(timeout_s) + " s";
        continue;
      }
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      rc = err == 0 ? 0 : -1;
      errno = err;
    }
    if (rc != 0) {
      last_error = errno == ECONNREFUSED ? "connection refused" : std::strerror(errno);
      ::close(fd);
      continue;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    c.fd_ = fd;
    break;
  }
  ::freeaddrinfo(res);
  if (c.fd_ < 0) {
    if (last_error == "connection refused") return Status::Error("no server listening on " + peer + " (connection refused)");
    return Status::Error("cannot connect to " + peer + ": " + last_error);
  }
  return c;
}

Status Connection::Send(std::string_view payload) {
  if (fd_ < 0) return Status::Error("not connected to " + peer_);
  const std::string frame = EncodeFrame(payload);
  std::size_t sent = 0;
  while (sent < frame.size()) {
    const ssize_t n = ::send(fd_, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // the socket buffer is full: wait for room, bounded
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 10000) == 0) return Status::Error("timed out sending to " + peer_);
      continue;
    }
    if (n < 0 && (errno == EPIPE || errno == ECONNRESET)) return Status::Error("the server closed the connection on " + peer_);
    return Status::Error("cannot send to " + peer_ + ": " + std::strerror(errno));
  }
  return Status::Ok();
}

Status Connection::ReadAvailable() {
  if (fd_ < 0) return Status::Error("not connected to " + peer_);
  char buf[65536];
  for (;;) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n > 0) {
#ifdef TCP_QUICKACK
      // acknowledge at once: the server's sockets do not turn off Nagle's
      // algorithm, so a delayed acknowledgement here holds its next messages
      // back (the monitor's came in bursts of about 0.7 simulated s in sync
      // mode); Linux clears the flag after a while, so it is set on every read
      const int one = 1;
      ::setsockopt(fd_, IPPROTO_TCP, TCP_QUICKACK, &one, sizeof one);
#endif
      decoder_.Append(std::string_view(buf, static_cast<std::size_t>(n)));
      if (static_cast<std::size_t>(n) < sizeof buf) return Status::Ok();
      continue;
    }
    if (n == 0) {
      if (decoder_.buffered() > 0)
        return Status::Error("the server closed the connection on " + peer_ + " in the middle of a message");
      return Status::Error("the server closed the connection on " + peer_);
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::Ok();
    if (errno == ECONNRESET) return Status::Error("the server closed the connection on " + peer_ + " (reset)");
    return Status::Error("cannot read from " + peer_ + ": " + std::strerror(errno));
  }
}

Result<bool> Connection::NextBuffered(std::string_view* payload) {
  switch (decoder_.Next(payload)) {
    case FrameResult::kFrame: return true;
    case FrameResult::kNeedMore: return false;
    case FrameResult::kOversized: break;
  }
  return Status::Error("malformed stream on " + peer_ + ": a length prefix of " +
                       std::to_string(decoder_.refused_length()) + " bytes exceeds the limit of " +
                       std::to_string(decoder_.max_length()));
}

Result<std::string_view> Connection::Receive(double timeout_s) {
  const double deadline = Now() + timeout_s;
  for (;;) {
    // a message already buffered
    std::string_view msg;
    auto got = NextBuffered(&msg);
    if (!got.ok()) return got.status();
    if (*got) return msg;
    // wait for more bytes
    const double left = deadline - Now();
    pollfd p{fd_, POLLIN, 0};
    const int rc = left > 0 ? ::poll(&p, 1, ToMillis(left)) : 0;
    if (rc < 0 && errno == EINTR) continue;
    if (rc < 0) return Status::Error("cannot wait for " + peer_ + ": " + std::strerror(errno));
    if (rc == 0) return Status::Error("timed out after " + SecondsText(timeout_s) + " s waiting for a message on " + peer_);
    KA_RETURN_IF_ERROR(ReadAvailable());
  }
}

Result<int> WaitReadable(Connection* const* conns, int n, double timeout_s, bool* readable) {
  std::vector<pollfd> fds(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) fds[static_cast<std::size_t>(i)] = {conns[i]->fd(), POLLIN, 0};
  for (;;) {
    const int rc = ::poll(fds.data(), static_cast<nfds_t>(n), ToMillis(timeout_s));
    if (rc < 0 && errno == EINTR) continue;
    if (rc < 0) return Status::Error(std::string("poll failed: ") + std::strerror(errno));
    for (int i = 0; i < n; ++i)
      readable[i] = (fds[static_cast<std::size_t>(i)].revents & (POLLIN | POLLHUP | POLLERR)) != 0;
    return rc;
  }
}

}  // namespace ka::simspark
