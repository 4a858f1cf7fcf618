#include "simspark/rvdraw_sender.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "simspark/rvdraw.h"
#include "simspark/rvdraw_for_test.h"

namespace ka::simspark {
namespace {

using testing::UdpViewer;

TEST(RvDrawSender, ParsesHostAndPort) {
  auto a = ParseRvDrawTarget("127.0.0.1");
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, kRvDrawPort);
  auto b = ParseRvDrawTarget("viewer.local:40000");
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(b->host, "viewer.local");
  EXPECT_EQ(b->port, 40000);
}

TEST(RvDrawSender, BadInputIsNamed) {
  for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
           {"127.0.0.1:x", "--draw: bad port 'x'"},
           {"127.0.0.1:", "--draw: bad port ''"},
           {"127.0.0.1:0", "--draw: bad port '0'"},
           {"127.0.0.1:65536", "--draw: bad port '65536'"},
           {"127.0.0.1:12x", "--draw: bad port '12x'"},
           {"127.0.0.1: 80", "--draw: bad port ' 80'"},
           {"", "--draw: bad host"},
           {":32769", "--draw: bad host"},
           {"::1", "--draw: bad host"},
       }) {
    auto r = RvDrawSender::Open(text);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.status().message().rfind(says, 0), 0u) << text << ": " << r.status().message();
    EXPECT_EQ(r.status().message().find('\n'), std::string::npos);
  }
  // a name that does not resolve (.invalid never does, RFC 6761)
  auto r = RvDrawSender::Open("no-such-viewer.invalid:32769");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message().rfind("--draw: cannot resolve host 'no-such-viewer.invalid'", 0), 0u)
      << r.status().message();
}

TEST(RvDrawSender, TheViewerReceivesTheExactBytes) {
  UdpViewer viewer;
  ASSERT_TRUE(viewer.ok());
  auto s = RvDrawSender::Open(viewer.address());
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->peer(), viewer.address());
  RvBeliefs b;
  b.agent = "L1";
  b.head_m = {1, 2, 0.5};
  b.self = {{1, 2}, 0.3};
  b.balls = {{"naive", {2, 2}, {255, 0, 0, 255}}, {"ekf", {2.1, 1.9}, {0, 255, 0, 255}}};
  const std::vector<std::string> datagrams = RvDrawBeliefs(b);
  ASSERT_GE(datagrams.size(), 2u);  // the cone's points alone fill more than one
  // moved before sending: the socket goes with it
  RvDrawSender moved = std::move(s).value();
  moved.Send(datagrams);
  EXPECT_EQ(moved.sent(), static_cast<long long>(datagrams.size()));
  EXPECT_EQ(moved.dropped(), 0);
  const auto got = viewer.Receive(datagrams.size(), 2000, 5000);
  ASSERT_EQ(got.size(), datagrams.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], datagrams[i]) << "datagram " << i;
}

TEST(RvDrawSender, NoViewerListeningNeverFails) {
  int port = 0;
  {
    UdpViewer probe;  // a port that was free a moment ago, now closed
    port = probe.port();
  }
  auto s = RvDrawSender::Open("127.0.0.1:" + std::to_string(port));
  ASSERT_TRUE(s.ok()) << s.status().message();
  const std::vector<std::string> d(3, std::string(100, 'x'));
  // loopback answers with port unreachable: later sends see ECONNREFUSED, counted, not fatal
  for (int i = 0; i < 20; ++i) s->Send(d);
  EXPECT_EQ(s->sent() + s->dropped(), 60);
  EXPECT_GT(s->sent(), 0);
  // a closed sender drops everything
  s->Close();
  s->Send(d);
  EXPECT_EQ(s->sent() + s->dropped(), 63);
}

}  // namespace
}  // namespace ka::simspark
