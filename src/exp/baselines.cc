#include "exp/baselines.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "exp/parallel.h"
#include "keepaway/policy.h"
#include "track/factory.h"

namespace ka::exp {

const std::vector<PaperTable2>& PaperTable2Rows() {
  static const std::vector<PaperTable2> rows = {
      {"random", 9.26, 11.66, 25.9}, {"always-hold", 18.06, 26.31, 45.7}, {"hand-coded", 9.34, 12.25, 31.1}};
  return rows;
}

double ImprovementPct(double naive_s, double ekf_s) { return naive_s > 0 ? 100.0 * (ekf_s - naive_s) / naive_s : 0.0; }

PairedChange PairedImprovement(const CellResult& naive, const CellResult& other) {
  std::vector<double> a, b;
  for (const auto& e : naive.episodes) a.push_back(e.duration_s);
  for (const auto& e : other.episodes) b.push_back(e.duration_s);
  return PairedRelativeChange(a, b);
}

const CellResult* BaselinesResult::Find(const std::string& behavior, const std::string& tracker) const {
  for (const auto& c : cells)
    if (c.behavior == behavior && c.tracker == tracker) return &c;
  return nullptr;
}

void SummarizeCell(CellResult& cell) {
  std::vector<double> d;
  PassSummary& ps = cell.passes;
  ps = {};
  cell.ended_out = cell.ended_taken = cell.ended_time = 0;
  cell.decisions = cell.pass_decisions = cell.kick_misses = cell.falls = 0;
  cell.heard_ball_cycles = 0;
  cell.contact = {};
  double skill = 0, speed = 0, dist = 0, err = 0, unseen = 0;
  for (const auto& e : cell.episodes) {
    err += e.keeper_ball_error_m;
    unseen += e.keeper_ball_unseen;
    cell.heard_ball_cycles += e.heard_ball_cycles;
    d.push_back(e.duration_s);
    cell.ended_out += e.reason == keepaway::EndReason::kOut;
    cell.ended_taken += e.reason == keepaway::EndReason::kTaken;
    cell.ended_time += e.reason == keepaway::EndReason::kTimeLimit;
    cell.decisions += e.decisions;
    cell.pass_decisions += e.pass_decisions;
    cell.kick_misses += e.kick_misses;
    cell.falls += e.falls;
    cell.contact.Add(e.contact);
    // every kick of a keeper, by how it ended
    for (const auto& p : e.passes) {
      ++ps.kicks;
      ps.received += p.outcome == "received";
      ps.to_intended += p.to_intended;
      ps.intercepted += p.outcome == "intercepted";
      ps.out += p.outcome == "out";
      ps.stopped += p.outcome == "stopped";
      ps.ended += p.outcome == "ended";
      skill += p.skill_s;
      speed += p.speed_mps;
      dist += p.distance_m;
    }
  }
  cell.duration = Summarize(d);
  if (!cell.episodes.empty()) {
    cell.keeper_ball_error_m = err / static_cast<double>(cell.episodes.size());
    cell.keeper_ball_unseen = unseen / static_cast<double>(cell.episodes.size());
  }
  if (ps.kicks > 0) {
    const double k = static_cast<double>(ps.kicks);
    ps.mean_skill_s = skill / k;
    ps.mean_speed_mps = speed / k;
    ps.mean_distance_m = dist / k;
    ps.success_rate = static_cast<double>(ps.received) / k;
  }
}

Result<BaselinesResult> RunBaselines(const Config& c, const BaselinesOptions& o) {
  // refuse bad input before running anything
  if (o.episodes < 1) return Status::Error("--episodes must be at least 1 (got " + std::to_string(o.episodes) + ")");
  if (o.threads < 1) return Status::Error("--threads must be at least 1");
  for (int ep : o.episodes_to_log)
    if (ep < 0 || ep >= o.episodes)
      return Status::Error("--episodes-to-log: episode " + std::to_string(ep) + " is not run (--episodes " +
                           std::to_string(o.episodes) + ")");
  KA_RETURN_IF_ERROR(c.Validate());
  for (const auto& b : o.behaviors) KA_RETURN_IF_ERROR(keepaway::MakeBaselinePolicy(b, c.keepaway.keepers, c.keepaway.takers).status());
  for (const auto& t : o.trackers) KA_RETURN_IF_ERROR(track::MakeTracker(t, c.track).status());
  KA_RETURN_IF_ERROR(track::MakeTracker(o.taker_tracker, c.track).status());

  BaselinesResult res;
  res.options = o;
  res.keepers = c.keepaway.keepers;
  res.takers = c.keepaway.takers;
  for (const auto& b : o.behaviors)
    for (const auto& t : o.trackers) {
      CellResult cell;
      cell.behavior = b;
      cell.tracker = t;
      cell.episodes.resize(static_cast<std::size_t>(o.episodes));
      res.cells.push_back(std::move(cell));
    }

  // the recorded episodes, one slot each
  for (const auto& cell : res.cells)
    for (int ep : o.episodes_to_log)
      res.recordings.emplace_back(c, cell.behavior + " " + cell.tracker + " episode " + std::to_string(ep) + ", seed " +
                                         std::to_string(o.seed));
  const auto recording = [&](int cell, int ep) -> EpisodeRecording* {
    const auto it = std::find(o.episodes_to_log.begin(), o.episodes_to_log.end(), ep);
    if (it == o.episodes_to_log.end()) return nullptr;
    return &res.recordings[static_cast<std::size_t>(cell) * o.episodes_to_log.size() +
                           static_cast<std::size_t>(it - o.episodes_to_log.begin())];
  };

  // every (cell, episode) is an independent job writing its own slot
  const auto t0 = std::chrono::steady_clock::now();
  const int jobs = static_cast<int>(res.cells.size()) * o.episodes;
  std::vector<Status> status(static_cast<std::size_t>(jobs));
  ParallelFor(jobs, o.threads, [&](int j) {
    CellResult& cell = res.cells[static_cast<std::size_t>(j / o.episodes)];
    const int ep = j % o.episodes;
    std::vector<std::unique_ptr<keepaway::KeeperPolicy>> owned;
    std::vector<keepaway::KeeperPolicy*> policies;
    for (int k = 0; k < c.keepaway.keepers; ++k) {
      owned.push_back(std::move(keepaway::MakeBaselinePolicy(cell.behavior, c.keepaway.keepers, c.keepaway.takers)).value());
      policies.push_back(owned.back().get());
    }
    KeepawayEpisodeSpec spec{ep, o.seed, cell.tracker, o.taker_tracker};
    auto r = RunKeepawayEpisode(c, spec, policies, nullptr, recording(j / o.episodes, ep));
    if (!r.ok()) {
      status[j] = r.status();
      return;
    }
    cell.episodes[static_cast<std::size_t>(ep)] = std::move(r).value();
  });
  for (const auto& s : status) KA_RETURN_IF_ERROR(s);
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // the summaries
  for (auto& cell : res.cells) {
    SummarizeCell(cell);
    for (const auto& e : cell.episodes) res.sim_seconds += e.duration_s;
  }
  return res;
}

}  // namespace ka::exp
