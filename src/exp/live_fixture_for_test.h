// Test helper for the live commands against fake servers: the recorded
// session of testdata/simspark (an agent's messages and the monitor's), and
// a stream's frames split at seeded points, as a server's writes arrive.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "exp/simspark_live.h"
#include "simspark/fixtures_for_test.h"
#include "simspark/framing.h"
#include "simspark/transcript.h"

namespace ka::exp::testing {

// `msgs` framed (and `tail` appended), cut into chunks of 1-4000 bytes at points drawn from `seed`.
inline std::vector<std::string> Chunks(const std::vector<std::string_view>& msgs, std::uint64_t seed,
                                       const std::string& tail = {}) {
  std::string bytes;
  for (auto m : msgs) simspark::AppendFrame(m, &bytes);
  bytes += tail;
  Rng rng(seed);
  std::vector<std::string> out;
  for (std::size_t pos = 0; pos < bytes.size();) {
    const std::size_t len = std::min<std::size_t>(bytes.size() - pos, 1 + rng.UniformInt(4000));
    out.push_back(bytes.substr(pos, len));
    pos += len;
  }
  return out;
}

// The session of pair_alpha.txt (agent Alpha 1) and pair_monitor.txt (its monitor).
struct Fixture {
  std::string agent_text = simspark::testing::ReadFixture("pair_alpha.txt");
  std::string monitor_text = simspark::testing::ReadFixture("pair_monitor.txt");
  std::vector<std::string_view> agent_lines = simspark::TranscriptLines(agent_text);
  std::vector<std::string_view> monitor_lines = simspark::TranscriptLines(monitor_text);
};

// The server options of a run against the fake servers: their ports, the session's team, and a
// short silence timeout.
inline live::ServerOptions FakeServerOptions(int port, int monitor_port) {
  live::ServerOptions s;
  s.agent_port = port;
  s.monitor_port = monitor_port;
  s.timeout_s = 2.0;
  s.team = "Alpha";
  return s;
}

// `simspark agent` against the fake servers for `seconds`, beamed where the session's agent was.
inline SimsparkAgentOptions FakeAgentOptions(int port, int monitor_port, double seconds) {
  SimsparkAgentOptions o;
  o.server = FakeServerOptions(port, monitor_port);
  o.seconds = seconds;
  o.beam_x_m = -2;
  o.beam_y_m = 0;
  return o;
}

}  // namespace ka::exp::testing
