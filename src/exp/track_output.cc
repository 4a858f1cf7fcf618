#include "exp/track_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/io.h"
#include "core/version.h"
#include "exp/plot.h"
#include "exp/stats.h"

namespace ka::exp {

namespace {

const TrackerSummary* Find(const TrackResult& r, const std::string& name) {
  for (const auto& s : r.summary)
    if (s.name == name) return &s;
  return nullptr;
}

double Improvement(double naive, double ours) { return naive > 0 ? 100.0 * (naive - ours) / naive : 0.0; }

int IndexOf(const TrackResult& r, const std::string& name) {
  for (std::size_t k = 0; k < r.trackers.size(); ++k)
    if (r.trackers[k] == name) return static_cast<int>(k);
  return -1;
}

// One number of one tracker, seed by seed.
std::vector<double> OverSeeds(const TrackResult& r, std::size_t tracker, double TrackerSummary::*field) {
  std::vector<double> v;
  for (const auto& seed : r.seed_summaries) v.push_back(seed[tracker].*field);
  return v;
}

// The index of the largest naive error in the series, to centre the zoomed panel on.
double ZoomCentre(const Series& s, int naive, bool x_axis) {
  double best = -1, t = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const double e = x_axis ? std::abs(s.est_x[naive][i] - s.true_x[i]) : std::abs(s.est_y[naive][i] - s.true_y[i]);
    if (e > best) best = e, t = s.t[i];
  }
  return t;
}

}  // namespace

nlohmann::json RunMetadata(const std::string& command, std::uint64_t seed, const std::vector<std::string>& overrides) {
  nlohmann::json j;
  j["version"] = kVersion;
  j["revision"] = SourceRevision();
  j["source_modified"] = SourceModified();
  j["command"] = command;
  j["seed"] = seed;
  j["overrides"] = overrides;
  return j;
}

std::vector<double> Table1ImprovementsOverSeeds(const TrackResult& r, bool x_axis) {
  std::vector<double> out;
  const int n = IndexOf(r, "naive"), e = IndexOf(r, "ekf");
  if (n < 0 || e < 0) return out;
  const double TrackerSummary::*field = x_axis ? &TrackerSummary::mae_x_m : &TrackerSummary::mae_y_m;
  for (const auto& seed : r.seed_summaries) out.push_back(Improvement(seed[n].*field, seed[e].*field));
  return out;
}

nlohmann::json SpreadJson(const std::vector<double>& per_seed) {
  const Spread s = SpreadOf(per_seed);
  nlohmann::json j = {{"per_seed", per_seed}, {"n", s.mean_ci.n}};
  if (per_seed.empty()) return j;
  j["mean"] = s.mean_ci.mean;
  j["min"] = s.min;
  j["max"] = s.max;
  j["sd"] = OrNull(per_seed.size() > 1, s.mean_ci.sd);
  j["ci95"] = OrNull(per_seed.size() > 1, s.mean_ci.ci95);
  return j;
}

nlohmann::json TrackSummaryJson(const TrackResult& r, const std::vector<std::string>& overrides) {
  nlohmann::json j = RunMetadata(r.replayed_from.empty() ? "track" : "track --replay", r.options.seed, overrides);
  j["runs"] = r.runs.size();
  j["seeds"] = r.replayed_from.empty() ? r.options.seeds : 1;
  j["runs_per_seed"] = r.replayed_from.empty() ? r.options.runs : static_cast<int>(r.runs.size());
  j["scenario"] = r.replayed_from.empty() ? r.options.scenario : "replay";
  if (!r.replayed_from.empty()) j["replayed_from"] = r.replayed_from;
  j["control_tracker"] = r.options.control_tracker;
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["speed_x_realtime"] = OrNull(r.wall_seconds > 0, r.sim_seconds / r.wall_seconds);
  const TrackerSummary* naive = Find(r, "naive");
  const TrackerSummary* ekf = Find(r, "ekf");
  if (naive && ekf) {
    j["table1"]["x"] = {{"naive_m", naive->mae_x_m}, {"ekf_m", ekf->mae_x_m},
                        {"improvement_pct", Improvement(naive->mae_x_m, ekf->mae_x_m)}};
    j["table1"]["y"] = {{"naive_m", naive->mae_y_m}, {"ekf_m", ekf->mae_y_m},
                        {"improvement_pct", Improvement(naive->mae_y_m, ekf->mae_y_m)}};
    // the spread of the improvement over the root seeds
    if (!r.seed_summaries.empty()) {
      j["table1"]["x"]["improvement_pct_over_seeds"] = SpreadJson(Table1ImprovementsOverSeeds(r, true));
      j["table1"]["y"]["improvement_pct_over_seeds"] = SpreadJson(Table1ImprovementsOverSeeds(r, false));
    }
  }
  j["paper"]["table1"]["x"] = {{"naive_m", PaperTable1::kNaiveX}, {"ekf_m", PaperTable1::kEkfX}, {"improvement_pct", PaperTable1::kImprX}};
  j["paper"]["table1"]["y"] = {{"naive_m", PaperTable1::kNaiveY}, {"ekf_m", PaperTable1::kEkfY}, {"improvement_pct", PaperTable1::kImprY}};
  for (std::size_t k = 0; k < r.summary.size(); ++k) {
    const TrackerSummary& s = r.summary[k];
    const bool any = s.cycles > 0, in = s.inview_cycles > 0, out = s.cycles > s.inview_cycles;
    nlohmann::json t = {{"cycles", s.cycles},
                        {"mae_x_m", OrNull(any, s.mae_x_m)},
                        {"mae_y_m", OrNull(any, s.mae_y_m)},
                        {"rmse_m", OrNull(any, s.rmse_m)},
                        {"inview_mae_x_m", OrNull(in, s.inview_mae_x_m)},
                        {"inview_mae_y_m", OrNull(in, s.inview_mae_y_m)},
                        {"outview_mae_x_m", OrNull(out, s.outview_mae_x_m)},
                        {"outview_mae_y_m", OrNull(out, s.outview_mae_y_m)},
                        {"inview_fraction", OrNull(any, s.inview_fraction)},
                        {"outview_sq_error_share", OrNull(any, s.outview_sq_share)},
                        {"ego_mae_x_m", OrNull(any, s.ego_mae_x_m)},
                        {"ego_mae_y_m", OrNull(any, s.ego_mae_y_m)},
                        {"divergence_resets", s.divergence_resets},
                        {"jump_resets", s.jump_resets},
                        {"gated_measurements", s.rejected}};
    if (!r.seed_summaries.empty()) {
      t["over_seeds"] = {{"mae_x_m", SpreadJson(OverSeeds(r, k, &TrackerSummary::mae_x_m))},
                         {"mae_y_m", SpreadJson(OverSeeds(r, k, &TrackerSummary::mae_y_m))},
                         {"inview_mae_x_m", SpreadJson(OverSeeds(r, k, &TrackerSummary::inview_mae_x_m))},
                         {"inview_mae_y_m", SpreadJson(OverSeeds(r, k, &TrackerSummary::inview_mae_y_m))}};
    }
    j["trackers"][s.name] = t;
  }
  // what happened in the runs
  long long cycles = 0, goals = 0, kicks = 0, falls = 0, frames = 0, with_ball = 0, heard = 0;
  double sl_x = 0, sl_y = 0;
  for (const auto& run : r.runs) {
    cycles += run.cycles;
    goals += run.goal ? 1 : 0;
    kicks += run.kicks;
    falls += run.falls;
    frames += run.frames;
    with_ball += run.frames_with_ball;
    heard += run.heard_used;
    sl_x += run.self_loc_abs_x;
    sl_y += run.self_loc_abs_y;
  }
  j["episodes"] = {{"scored_cycles", cycles}, {"goals", goals}, {"kicks", kicks}, {"falls", falls},
                   {"camera_frames", frames},
                   {"frames_with_ball_fraction", OrNull(frames > 0, static_cast<double>(with_ball) / std::max<double>(1, static_cast<double>(frames)))},
                   {"heard_balls_used", heard},
                   {"self_localization_mae_x_m", OrNull(cycles > 0, sl_x / std::max<double>(1, static_cast<double>(cycles)))},
                   {"self_localization_mae_y_m", OrNull(cycles > 0, sl_y / std::max<double>(1, static_cast<double>(cycles)))}};
  // the landmarks the localiser could take: their errors by true distance
  LandmarkErrorSums lm;
  for (const auto& run : r.runs) lm.Add(run.landmarks);
  nlohmann::json bins = nlohmann::json::array();
  for (int b = 0; b < LandmarkErrorSums::kBins; ++b) {
    const double n = std::max<double>(1, static_cast<double>(lm.n[b]));
    const bool any = lm.n[b] > 0;
    bins.push_back({{"distance_from_m", b == 0 ? 0.0 : LandmarkErrorSums::kBinEdgesM[b - 1]},
                    {"distance_to_m", b == LandmarkErrorSums::kBins - 1 ? nlohmann::json(nullptr) : nlohmann::json(LandmarkErrorSums::kBinEdgesM[b])},
                    {"n", lm.n[b]},
                    {"range_mae_m", OrNull(any, lm.abs_range[b] / n)},
                    {"cross_mae_m", OrNull(any, lm.abs_cross[b] / n)},
                    {"range_bias_m", OrNull(any, lm.range[b] / n)},
                    {"cross_bias_m", OrNull(any, lm.cross[b] / n)}});
  }
  j["episodes"]["landmark_errors"] = {
      {"definition", "landmarks placed with the camera pose the agent believed, against the field's seen from the true pose; "
                     "along (range) and across the line of sight, by true distance; frames upright with no kick or get-up"},
      {"bins", bins}};
  // the scored cycles split by what the body did: where the errors come from
  std::array<ActivitySums, kActivities> act;
  for (const auto& run : r.runs)
    for (int a = 0; a < kActivities; ++a) act[a].Add(run.by_activity[a]);
  nlohmann::json split = nlohmann::json::array();
  for (int a = 0; a < kActivities; ++a) {
    const ActivitySums& s = act[a];
    const bool any = s.cycles > 0;
    const double n = std::max<double>(1, static_cast<double>(s.cycles));
    nlohmann::json trackers = nlohmann::json::object();
    for (std::size_t k = 0; k < s.errors.size() && k < r.trackers.size(); ++k) {
      const TrackerSummary t = SummarizeErrors(r.trackers[k], s.errors[k]);
      const bool scored = t.cycles > 0, in = t.inview_cycles > 0;
      trackers[t.name] = {{"inview_cycles", t.inview_cycles},
                          {"mae_x_m", OrNull(scored, t.mae_x_m)},
                          {"mae_y_m", OrNull(scored, t.mae_y_m)},
                          {"inview_mae_x_m", OrNull(in, t.inview_mae_x_m)},
                          {"inview_mae_y_m", OrNull(in, t.inview_mae_y_m)},
                          {"ego_mae_x_m", OrNull(scored, t.ego_mae_x_m)},
                          {"ego_mae_y_m", OrNull(scored, t.ego_mae_y_m)}};
    }
    split.push_back({{"activity", ActivityName(static_cast<Activity>(a))},
                     {"cycles", s.cycles},
                     {"share", OrNull(cycles > 0, static_cast<double>(s.cycles) / std::max<double>(1, static_cast<double>(cycles)))},
                     {"self_localization_mae_x_m", OrNull(any, s.self_abs_x / n)},
                     {"self_localization_mae_y_m", OrNull(any, s.self_abs_y / n)},
                     {"self_localization_mae_theta_rad", OrNull(any, s.self_abs_theta / n)},
                     {"trackers", trackers}});
  }
  j["episodes"]["by_activity"] = {
      {"definition", "the scored cycles split by what the body did: walking (or standing), a kick or a get-up running "
                     "(skill), lying; field-frame errors through the agent's pose belief"},
      {"activities", split}};
  return j;
}

std::string FormatTrackTable(const TrackResult& r) {
  std::string out;
  char buf[256];
  const TrackerSummary* naive = Find(r, "naive");
  const TrackerSummary* ekf = Find(r, "ekf");
  std::snprintf(buf, sizeof buf, "Table I (%zu runs, scenario %s): mean absolute error of the global ball estimate\n",
                r.runs.size(), r.replayed_from.empty() ? r.options.scenario.c_str() : "replay");
  out += buf;
  out += "axis  naive (m)  ekf (m)  improvement  |  paper: naive   ekf    improvement\n";
  if (naive && ekf) {
    std::snprintf(buf, sizeof buf, "x     %8.4f  %7.4f  %9.1f %%  |         %6.3f  %6.3f  %6.1f %%\n", naive->mae_x_m,
                  ekf->mae_x_m, Improvement(naive->mae_x_m, ekf->mae_x_m), PaperTable1::kNaiveX, PaperTable1::kEkfX,
                  PaperTable1::kImprX);
    out += buf;
    std::snprintf(buf, sizeof buf, "y     %8.4f  %7.4f  %9.1f %%  |         %6.3f  %6.3f  %6.1f %%\n", naive->mae_y_m,
                  ekf->mae_y_m, Improvement(naive->mae_y_m, ekf->mae_y_m), PaperTable1::kNaiveY, PaperTable1::kEkfY,
                  PaperTable1::kImprY);
    out += buf;
  }
  if (r.options.seeds > 1 && r.replayed_from.empty()) {
    for (bool x : {true, false}) {
      const Spread sp = SpreadOf(Table1ImprovementsOverSeeds(r, x));
      std::snprintf(buf, sizeof buf, "%s improvement over %lld seeds: %.1f +- %.1f %% (95 %% CI; seeds %.1f to %.1f %%)\n",
                    x ? "x" : "y", sp.mean_ci.n, sp.mean_ci.mean, sp.mean_ci.ci95, sp.min, sp.max);
      out += buf;
    }
  }
  out += "\ntracker      mae_x    mae_y    rmse     inview_x inview_y ego_x    ego_y    resets\n";
  for (const auto& s : r.summary) {
    std::snprintf(buf, sizeof buf, "%-12s %.4f   %.4f   %.4f   %.4f   %.4f   %.4f   %.4f   %lld\n", s.name.c_str(),
                  s.mae_x_m, s.mae_y_m, s.rmse_m, s.inview_mae_x_m, s.inview_mae_y_m, s.ego_mae_x_m, s.ego_mae_y_m,
                  s.divergence_resets + s.jump_resets);
    out += buf;
  }
  if (r.wall_seconds > 0) {
    std::snprintf(buf, sizeof buf, "\nsimulated %.1f s in %.2f s wall: %.0fx real time\n", r.sim_seconds,
                  r.wall_seconds, r.sim_seconds / r.wall_seconds);
    out += buf;
  }
  return out;
}

Status WriteTrackOutputs(const TrackResult& r, const std::vector<std::string>& overrides, const std::string& dir,
                         const std::string& log_path) {
  KA_RETURN_IF_ERROR(EnsureDirectory(dir));
  // per-run errors
  CsvBuilder err;
  err.Field("run").Field("tracker").Field("cycles").Field("mae_x_m").Field("mae_y_m").Field("rmse_m")
      .Field("inview_cycles").Field("inview_mae_x_m").Field("inview_mae_y_m");
  err.EndRow();
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    for (std::size_t k = 0; k < r.trackers.size(); ++k) {
      const TrackerSummary t = SummarizeErrors(r.trackers[k], r.runs[i].errors[k]);
      err.Field(static_cast<long long>(i)).Field(t.name).Field(t.cycles).Field(t.mae_x_m).Field(t.mae_y_m)
          .Field(t.rmse_m).Field(t.inview_cycles).Field(t.inview_mae_x_m).Field(t.inview_mae_y_m);
      err.EndRow();
    }
  }
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/errors.csv", err.text()));
  // the figure data: run 0 over time
  if (!r.runs.empty() && !r.runs[0].series.t.empty()) {
    const Series& s = r.runs[0].series;
    CsvBuilder csv;
    csv.Field("time_s").Field("true_x").Field("true_y");
    for (const auto& t : r.trackers) csv.Field("est_" + t + "_x").Field("est_" + t + "_y");
    csv.EndRow();
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      csv.Field(s.t[i]).Field(s.true_x[i]).Field(s.true_y[i]);
      for (std::size_t k = 0; k < r.trackers.size(); ++k) csv.Field(s.est_x[k][i]).Field(s.est_y[k][i]);
      csv.EndRow();
    }
    KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/series.csv", csv.text()));
    int naive = 0, ekf = 0;
    for (int k = 0; k < static_cast<int>(r.trackers.size()); ++k) {
      if (r.trackers[k] == "naive") naive = k;
      if (r.trackers[k] == "ekf") ekf = k;
    }
    for (int axis = 0; axis < 2; ++axis) {
      const bool x = axis == 0;
      const std::string a = x ? "x" : "y";
      const double c = ZoomCentre(s, naive, x);
      const double lo = std::max(s.t.front(), c - 3.5), hi = std::min(s.t.back(), lo + 7.0);
      Figure f;
      f.png_path = dir + (x ? "/fig1_ball_x.png" : "/fig2_ball_y.png");
      f.data_path = dir + "/series.csv";
      const int col_true = x ? 2 : 3;
      const int col_naive = 4 + 2 * naive + (x ? 0 : 1), col_ekf = 4 + 2 * ekf + (x ? 0 : 1);
      for (int zoom = 0; zoom < 2; ++zoom) {
        Panel p;
        p.title = zoom ? "(b) zoomed" : "(a) ball " + a + " in the field frame until the goal (run 0)";
        p.xlabel = "time (s)";
        p.ylabel = a + " (m)";
        if (zoom) p.xmin = lo, p.xmax = hi;
        p.lines = {{"ground truth", col_true, "lines", "black", 2.0},
                   {"naive", col_naive, "lines", "#d62728", 1.2},
                   {"EKF (paper)", col_ekf, "lines", "#1f77b4", 1.2}};
        f.panels.push_back(p);
      }
      KA_RETURN_IF_ERROR(DrawFigure(f));
    }
  }
  if (!log_path.empty()) {
    std::string text = TrackLogHeader(r.trackers);
    for (const auto& run : r.runs) text += run.log_csv;
    KA_RETURN_IF_ERROR(WriteFileAtomic(log_path, text));
  }
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/summary.json", TrackSummaryJson(r, overrides).dump(2) + "\n"));
  return Status::Ok();
}

}  // namespace ka::exp
