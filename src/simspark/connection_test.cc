#include "simspark/connection.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/rng.h"
#include "simspark/fake_server_for_test.h"
#include "simspark/fixtures_for_test.h"
#include "simspark/transcript.h"

namespace ka::simspark {
namespace {

using testing::FakeServer;

// framed messages cut into chunks at random points
std::vector<std::string> RandomChunks(const std::vector<std::string_view>& msgs, Rng& rng) {
  std::string bytes;
  for (auto m : msgs) AppendFrame(m, &bytes);
  std::vector<std::string> chunks;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t len = std::min<std::size_t>(bytes.size() - pos, 1 + rng.UniformInt(3000));
    chunks.push_back(bytes.substr(pos, len));
    pos += len;
  }
  return chunks;
}

TEST(Connection, ReceivesFixtureMessagesSplitAtRandomPoints) {
  const std::string text = testing::ReadFixture("pair_alpha.txt");
  auto lines = TranscriptLines(text);
  lines.resize(60);
  Rng rng(3);
  FakeServer server;
  ASSERT_TRUE(server.ok());
  server.Serve(RandomChunks(lines, rng), 300);
  auto c = Connection::Open("127.0.0.1", server.port(), 2.0, "agent port");
  ASSERT_TRUE(c.ok()) << c.status().message();
  ASSERT_TRUE(c->Send("(scene rsg/agent/nao/nao_hetero.rsg 0)").ok());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto m = c->Receive(2.0);
    ASSERT_TRUE(m.ok()) << m.status().message();
    ASSERT_EQ(*m, lines[i]) << "message " << i;
  }
  // then the server closes: a clear error
  auto end = c->Receive(2.0);
  ASSERT_FALSE(end.ok());
  EXPECT_NE(end.status().message().find("closed the connection"), std::string::npos) << end.status().message();
  // what we sent arrived framed
  EXPECT_EQ(server.received(), EncodeFrame("(scene rsg/agent/nao/nao_hetero.rsg 0)"));
}

TEST(Connection, NoServerListening) {
  // a port that was just free: bind, read the port, close
  int port = 0;
  {
    FakeServer probe;
    port = probe.port();
  }
  auto c = Connection::Open("127.0.0.1", port, 1.0, "agent port");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("no server listening on agent port 127.0.0.1:"), std::string::npos)
      << c.status().message();
}

TEST(Connection, ServerClosesInTheMiddleOfAMessage) {
  FakeServer server;
  const std::string frame = EncodeFrame("(time (now 1.00))");
  server.Serve({frame.substr(0, 9)}, 0);
  auto c = Connection::Open("127.0.0.1", server.port(), 2.0, "agent port");
  ASSERT_TRUE(c.ok());
  auto m = c->Receive(2.0);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("in the middle of a message"), std::string::npos) << m.status().message();
}

TEST(Connection, OversizedLengthPrefix) {
  FakeServer server;
  server.Serve({EncodeFrame("(ok)") + std::string("\x7f\x00\x00\x00", 4)}, 200);
  auto c = Connection::Open("127.0.0.1", server.port(), 2.0, "monitor port", 1 << 20);
  ASSERT_TRUE(c.ok());
  auto first = c->Receive(2.0);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(*first, "(ok)");
  auto m = c->Receive(2.0);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("length prefix of 2130706432 bytes exceeds the limit"), std::string::npos)
      << m.status().message();
}

TEST(Connection, TimeoutWhenTheServerIsSilent) {
  FakeServer server;
  server.Serve({}, 20000);  // until the client gives up
  auto c = Connection::Open("127.0.0.1", server.port(), 2.0, "agent port");
  ASSERT_TRUE(c.ok());
  auto m = c->Receive(0.05);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("timed out after 0.05 s"), std::string::npos) << m.status().message();
}

TEST(Connection, BadHostOrPort) {
  EXPECT_FALSE(Connection::Open("127.0.0.1", 0, 1.0, "agent port").ok());
  EXPECT_FALSE(Connection::Open("127.0.0.1", 70000, 1.0, "agent port").ok());
}

}  // namespace
}  // namespace ka::simspark
