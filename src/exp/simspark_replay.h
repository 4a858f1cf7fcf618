// `keepaway3d simspark replay`: decode a recorded agent session (one server
// message per line, as in testdata/simspark/), run every tracker on its
// vision percepts and, with the monitor transcript of the same session,
// score them against the true ball.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/config.h"
#include "exp/simspark_session.h"
#include "exp/track_experiment.h"

namespace ka::exp {

struct SimsparkReplayInput {
  std::string transcript_name;  // for the record (file name)
  std::string transcript_text;
  std::optional<std::string> monitor_name, monitor_text;
};

struct SimsparkReplayResult {
  SessionCounts counts;
  std::vector<std::array<std::string, 4>> ball_rows;  // percepts.csv rows
  std::string first_error;                            // the first line that did not decode
  long long first_error_line = 0;
  // with a monitor transcript
  long long monitor_messages = 0, monitor_parse_errors = 0;
  std::vector<TruthTimeline::Sample> truth;
  std::optional<TrackResult> tracking;  // one run: this agent
  double sim_seconds = 0;
};

// Bad input (exit 2): a transcript with nothing decodable, a monitor
// transcript with no decodable frame.
Result<SimsparkReplayResult> RunSimsparkReplay(const Config& config, const SimsparkReplayInput& in,
                                               const EvaluationOptions& eval);

nlohmann::json SimsparkReplaySummary(const SimsparkReplayResult& r, const SimsparkReplayInput& in,
                                     const std::vector<std::string>& overrides);
// percepts.csv, summary.json and, with a monitor, truth.csv (the true ball
// over game time) and tracking.csv (per cycle: truth and every estimate).
Status WriteSimsparkReplay(const SimsparkReplayResult& r, const SimsparkReplayInput& in,
                           const std::vector<std::string>& overrides, const std::string& dir);
// The short human report.
std::string FormatSimsparkReplay(const SimsparkReplayResult& r);

}  // namespace ka::exp
