#include "exp/simspark_replay.h"

#include <cstdio>

#include "core/io.h"
#include "exp/track_output.h"
#include "simspark/transcript.h"

namespace ka::exp {

Result<SimsparkReplayResult> RunSimsparkReplay(const Config& config, const SimsparkReplayInput& in,
                                               const EvaluationOptions& eval) {
  SimsparkReplayResult r;
  // the monitor first: its team names tell the agent its own team
  simspark::MonitorScene scene;
  TruthTimeline truth;
  if (in.monitor_text) {
    for (std::string_view line : simspark::TranscriptLines(*in.monitor_text)) {
      ++r.monitor_messages;
      if (!scene.Apply(line).ok()) {
        ++r.monitor_parse_errors;
        continue;
      }
      truth.Add(scene);
    }
    if (r.monitor_messages == r.monitor_parse_errors)
      return Status::Error("no decodable monitor message in " + in.monitor_name.value_or("the monitor transcript"));
    r.truth = truth.samples();
  }

  // the agent's messages, each through the agent
  auto agent = MakeNaoAgent(config);
  if (!agent.ok()) return agent.status();
  live::NaoAgent& a = **agent;
  long long line_no = 0;
  for (std::string_view line : simspark::TranscriptLines(in.transcript_text)) {
    ++line_no;
    const Status s = a.OnMessage(line);
    if (!s.ok() && r.first_error.empty()) {
      r.first_error = s.message();
      r.first_error_line = line_no;
    }
    // the own team's name, once the side is known
    if (a.side() != simspark::Side::kNone && in.monitor_text) {
      a.set_team(a.side() == simspark::Side::kLeft ? scene.team_left() : scene.team_right());
    }
  }
  r.counts = a.counts();
  r.ball_rows = a.ball_rows();
  if (r.counts.messages == r.counts.parse_errors)
    return Status::Error("no decodable SimSpark message in " + in.transcript_name +
                         (r.first_error.empty() ? std::string(" (empty)") : " (first error: " + r.first_error + ")"));
  if (!a.cycles().empty()) r.sim_seconds = a.cycles().back().now_s - a.cycles().front().now_s + 0.02;

  // scoring against the monitor's truth
  if (in.monitor_text) {
    TrackResult tr;
    tr.options.scenario = "simspark-replay";
    tr.options.runs = 1;
    tr.trackers = a.tracker_names();
    tr.runs.push_back(Evaluate(a, truth, eval));
    tr.replayed_from = in.transcript_name;
    Summarize(tr);
    r.tracking = std::move(tr);
  }
  return r;
}

nlohmann::json SimsparkReplaySummary(const SimsparkReplayResult& r, const SimsparkReplayInput& in,
                                     const std::vector<std::string>& overrides) {
  nlohmann::json j = RunMetadata("simspark replay", 0, overrides);
  j.erase("seed");  // nothing random in a replay
  j["transcript"] = in.transcript_name;
  j["messages"] = r.counts.messages;
  j["see_messages"] = r.counts.see_messages;
  j["ball_percepts"] = r.counts.ball_percepts;
  j["hear_messages"] = r.counts.hear_messages;
  j["parse_errors"] = r.counts.parse_errors;
  j["unknown_predicates"] = r.counts.unknown_predicates;
  j["sim_seconds"] = r.sim_seconds;
  if (!r.first_error.empty()) j["first_parse_error"] = {{"line", r.first_error_line}, {"error", r.first_error}};
  if (in.monitor_name) {
    j["monitor_transcript"] = *in.monitor_name;
    j["monitor_messages"] = r.monitor_messages;
    j["monitor_parse_errors"] = r.monitor_parse_errors;
    j["truth_samples"] = r.truth.size();
  }
  if (r.tracking) {
    const TrackResult& t = *r.tracking;
    j["scored_cycles"] = t.runs.empty() ? 0 : t.runs[0].cycles;
    j["frame"] = "global, estimates placed with the robot's true pose from the monitor";
    for (const TrackerSummary& s : t.summary) {
      j["trackers"][s.name] = {{"mae_x_m", s.mae_x_m},
                               {"mae_y_m", s.mae_y_m},
                               {"rmse_m", s.rmse_m},
                               {"inview_mae_x_m", s.inview_mae_x_m},
                               {"inview_mae_y_m", s.inview_mae_y_m},
                               {"divergence_resets", s.divergence_resets},
                               {"jump_resets", s.jump_resets}};
    }
  }
  return j;
}

Status WriteSimsparkReplay(const SimsparkReplayResult& r, const SimsparkReplayInput& in,
                           const std::vector<std::string>& overrides, const std::string& dir) {
  KA_RETURN_IF_ERROR(EnsureDirectory(dir));
  // the ball percepts exactly as sent
  CsvBuilder p;
  p.Field("time_s").Field("distance_m").Field("horizontal_deg").Field("vertical_deg");
  p.EndRow();
  for (const auto& row : r.ball_rows) {
    for (const auto& f : row) p.Field(f);
    p.EndRow();
  }
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/percepts.csv", p.text()));
  if (in.monitor_text) {
    // the true ball trajectory
    CsvBuilder t;
    t.Field("game_time_s").Field("ball_x").Field("ball_y").Field("ball_z");
    t.EndRow();
    for (const auto& s : r.truth) {
      t.Field(s.time_s).Field(s.ball.x).Field(s.ball.y).Field(s.ball.z);
      t.EndRow();
    }
    KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/truth.csv", t.text()));
  }
  if (r.tracking && !r.tracking->runs.empty()) {
    // per scored cycle: the truth and every estimate, global
    const TrackResult& tr = *r.tracking;
    const Series& s = tr.runs[0].series;
    CsvBuilder c;
    c.Field("game_time_s").Field("true_x").Field("true_y");
    for (const auto& n : tr.trackers) c.Field("est_" + n + "_x").Field("est_" + n + "_y");
    c.EndRow();
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      c.Field(s.t[i]).Field(s.true_x[i]).Field(s.true_y[i]);
      for (std::size_t k = 0; k < tr.trackers.size(); ++k) c.Field(s.est_x[k][i]).Field(s.est_y[k][i]);
      c.EndRow();
    }
    KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/tracking.csv", c.text()));
  }
  return WriteFileAtomic(dir + "/summary.json", SimsparkReplaySummary(r, in, overrides).dump(2) + "\n");
}

std::string FormatSimsparkReplay(const SimsparkReplayResult& r) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "messages %lld, See %lld, ball percepts %lld, hear %lld, parse errors %lld (%.2f s simulated)\n",
                r.counts.messages, r.counts.see_messages, r.counts.ball_percepts, r.counts.hear_messages,
                r.counts.parse_errors, r.sim_seconds);
  out += buf;
  if (r.tracking) {
    std::snprintf(buf, sizeof buf, "scored %lld cycles against the monitor's ball (global frame, true robot pose)\n",
                  r.tracking->runs.empty() ? 0LL : r.tracking->runs[0].cycles);
    out += buf;
    out += "tracker      mae_x    mae_y    rmse     inview_x inview_y\n";
    for (const auto& s : r.tracking->summary) {
      std::snprintf(buf, sizeof buf, "%-12s %.4f   %.4f   %.4f   %.4f   %.4f\n", s.name.c_str(), s.mae_x_m, s.mae_y_m,
                    s.rmse_m, s.inview_mae_x_m, s.inview_mae_y_m);
      out += buf;
    }
  }
  return out;
}

}  // namespace ka::exp
