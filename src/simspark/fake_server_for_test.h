// Test helper: a fake SimSpark server on 127.0.0.1 in a thread. It accepts
// one client, sends a script of raw bytes split into chunks at given
// points, then behaves as told (keep the connection open for a while, or
// close it). It also records what the client sent.
#pragma once

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace ka::simspark::testing {

class FakeServer {
 public:
  // Listens on an ephemeral loopback port.
  FakeServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ok_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && ::listen(fd_, 4) == 0;
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~FakeServer() {
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;

  bool ok() const { return ok_; }
  int port() const { return port_; }

  // Serves one client: sends `chunks` one write each (with a short pause
  // between them so they arrive as separate reads), then keeps the
  // connection open for `hold_ms` reading what the client sends, then closes.
  void Serve(std::vector<std::string> chunks, int hold_ms) {
    thread_ = std::thread([this, chunks = std::move(chunks), hold_ms] {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 5000) <= 0) return;  // bounded: no client, no hang
      const int c = ::accept(fd_, nullptr, nullptr);
      if (c < 0) return;
      for (const std::string& ch : chunks) {
        std::size_t sent = 0;
        while (sent < ch.size()) {
          const ssize_t n = ::send(c, ch.data() + sent, ch.size() - sent, MSG_NOSIGNAL);
          if (n <= 0) break;
          sent += static_cast<std::size_t>(n);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(300));
      }
      // read what the client sends until the hold time is over
      const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(hold_ms);
      char buf[4096];
      while (std::chrono::steady_clock::now() < end) {
        pollfd q{c, POLLIN, 0};
        if (::poll(&q, 1, 20) > 0) {
          const ssize_t n = ::recv(c, buf, sizeof buf, 0);
          if (n <= 0) break;
          received_.append(buf, static_cast<std::size_t>(n));
        }
      }
      // a graceful close: FIN after the data, then read what is still
      // coming so that the kernel does not answer it with a reset
      ::shutdown(c, SHUT_WR);
      const auto drain_end = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
      while (std::chrono::steady_clock::now() < drain_end) {
        pollfd q{c, POLLIN, 0};
        if (::poll(&q, 1, 20) <= 0) continue;
        const ssize_t n = ::recv(c, buf, sizeof buf, 0);
        if (n <= 0) break;
        received_.append(buf, static_cast<std::size_t>(n));
      }
      ::close(c);
      done_ = true;
    });
  }

  // What the client sent (valid after the serving thread ended).
  std::string received() {
    if (thread_.joinable()) thread_.join();
    return received_;
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  bool ok_ = false;
  std::thread thread_;
  std::string received_;
  std::atomic<bool> done_{false};
};

}  // namespace ka::simspark::testing
