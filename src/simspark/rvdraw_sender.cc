#include "simspark/rvdraw_sender.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "simspark/rvdraw.h"

namespace ka::simspark {

Result<RvDrawTarget> ParseRvDrawTarget(const std::string& host_port) {
  RvDrawTarget t;
  t.port = kRvDrawPort;
  const std::size_t colon = host_port.rfind(':');
  t.host = host_port.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = host_port.substr(colon + 1);
    // digits only: std::stoi would take "12x" or " 12"
    bool digits = !port.empty() && port.size() <= 5;
    for (char c : port) digits = digits && c >= '0' && c <= '9';
    const int p = digits ? std::stoi(port) : 0;
    if (p < 1 || p > 65535) return Status::Error("--draw: bad port '" + port + "' (HOST[:PORT], PORT 1-65535)");
    t.port = p;
  }
  if (t.host.empty() || t.host.find(':') != std::string::npos)
    return Status::Error("--draw: bad host in '" + host_port + "' (HOST[:PORT], an IPv4 address or name)");
  return t;
}

RvDrawSender::~RvDrawSender() { Close(); }

RvDrawSender::RvDrawSender(RvDrawSender&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)), peer_(std::move(o.peer_)), sent_(o.sent_), dropped_(o.dropped_) {}

RvDrawSender& RvDrawSender::operator=(RvDrawSender&& o) noexcept {
  if (this != &o) {
    Close();
    fd_ = std::exchange(o.fd_, -1);
    peer_ = std::move(o.peer_);
    sent_ = o.sent_;
    dropped_ = o.dropped_;
  }
  return *this;
}

void RvDrawSender::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Result<RvDrawSender> RvDrawSender::Open(const std::string& host_port) {
  auto t = ParseRvDrawTarget(host_port);
  if (!t.ok()) return t.status();
  addrinfo hints{};
  hints.ai_family = AF_INET;  // RoboViz listens on IPv4
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const std::string port_text = std::to_string(t->port);
  if (const int rc = ::getaddrinfo(t->host.c_str(), port_text.c_str(), &hints, &res); rc != 0 || res == nullptr)
    return Status::Error("--draw: cannot resolve host '" + t->host + "': " + ::gai_strerror(rc));
  RvDrawSender s;
  std::string last_error = "no address";
  for (addrinfo* ai = res; ai != nullptr && s.fd_ < 0; ai = ai->ai_next) {
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      last_error = std::strerror(errno);
      continue;
    }
    // connecting a UDP socket only fixes the peer: nothing is sent, no viewer needs to run
    if (::connect(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      last_error = std::strerror(errno);
      ::close(fd);
      continue;
    }
    char addr[INET_ADDRSTRLEN] = "?";
    ::inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(ai->ai_addr)->sin_addr, addr, sizeof addr);
    s.fd_ = fd;
    s.peer_ = std::string(addr) + ":" + port_text;
  }
  ::freeaddrinfo(res);
  if (s.fd_ < 0) return Status::Error("--draw: cannot open a UDP socket to " + host_port + ": " + last_error);
  return s;
}

void RvDrawSender::Send(const std::vector<std::string>& datagrams) {
  for (const std::string& d : datagrams) {
    if (fd_ < 0) {
      ++dropped_;
      continue;
    }
    ssize_t n;
    do {
      n = ::send(fd_, d.data(), d.size(), MSG_NOSIGNAL);
    } while (n < 0 && errno == EINTR);
    // EAGAIN (buffer full), ECONNREFUSED (no viewer: the ICMP of an earlier
    // datagram), anything else: dropped, the agent goes on
    if (n == static_cast<ssize_t>(d.size())) {
      ++sent_;
    } else {
      ++dropped_;
    }
  }
}

}  // namespace ka::simspark
