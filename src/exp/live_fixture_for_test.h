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

}  // namespace ka::exp::testing
