// Writes `learn` results: summary.json, the curve (CSV + Figure 5 PNG), the
// episodes of every run, the final policies, the printed table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/io.h"
#include "exp/learn.h"
#include "exp/plot.h"
#include "exp/track_output.h"
#include "rl/serialize.h"

namespace ka::exp {

namespace {

nlohmann::json LevelJson(const MeanCi& m) { return {{"mean_s", m.mean}, {"ci95_s", m.ci95}, {"n", m.n}}; }

// NaN (a grid point before a run's first episode) as an empty CSV field.
void FieldOrEmpty(CsvBuilder& csv, double v) {
  if (std::isfinite(v)) csv.Field(v);
  else csv.Empty();
}

std::string EpisodesFile(const std::string& tracker, int s) {
  return "episodes_" + tracker + "_seed" + std::to_string(s) + ".csv";
}

const char* TrackerColor(const std::string& t) { return t == "naive" ? "#1f77b4" : t == "ekf" ? "#d62728" : "#2ca02c"; }

}  // namespace

std::string PolicyFileName(const std::string& tracker, int seed_index, int keeper) {
  return tracker + "_seed" + std::to_string(seed_index) + "_keeper" + std::to_string(keeper + 1) + ".policy";
}

nlohmann::json LearnSummaryJson(const LearnResult& r, const std::vector<std::string>& overrides) {
  const LearnOptions& o = r.options;
  nlohmann::json j = RunMetadata("learn", o.seed, overrides);
  j["hours"] = o.hours;
  j["seeds"] = o.seeds;
  j["threads"] = o.threads;
  j["learner"] = o.learner;
  j["taker_tracker"] = o.taker_tracker;
  j["trackers"] = o.trackers;
  j["complete"] = r.complete;
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["speed_x_realtime"] = OrNull(r.wall_seconds > 0, r.sim_seconds / r.wall_seconds);
  j["window_episodes"] = r.params.window_episodes;
  j["eval_episodes"] = r.params.eval_episodes;
  j["sarsa"] = {{"alpha", r.params.sarsa.alpha},   {"epsilon", r.params.sarsa.epsilon},
                {"lambda", r.params.sarsa.lambda}, {"gamma", r.params.sarsa.gamma},
                {"tilings", r.params.sarsa.tilings}};
  for (const auto& c : r.curves) {
    nlohmann::json& cj = j["curves"][c.tracker];
    cj["final_mean_s"] = c.final_level.mean;
    cj["final_ci95_s"] = c.final_level.ci95;
    cj["final_n"] = c.final_level.n;
    cj["final_seed_mean_s"] = c.final_seeds.mean_ci.mean;
    cj["final_seed_ci95_s"] = OrNull(c.final_seeds.mean_ci.n > 1, c.final_seeds.mean_ci.ci95);
    cj["final_per_seed_s"] = c.final_per_seed;
    if (!c.final_per_seed.empty()) {
      cj["final_seed_min_s"] = c.final_seeds.min;
      cj["final_seed_max_s"] = c.final_seeds.max;
    }
    cj["start_mean_s"] = c.start_level.mean;
    cj["start_ci95_s"] = c.start_level.ci95;
    if (c.greedy.n > 0) cj["greedy"] = {{"mean_s", c.greedy.mean}, {"ci95_s", c.greedy.ci95}, {"seeds", c.greedy.n}};
    cj["csv"] = "curve.csv";
    for (int s = 0; s < o.seeds; ++s)
      if (const LearnRun* run = r.Find(c.tracker, s)) {
        cj["runs"].push_back({{"seed_index", s},
                              {"episodes", run->episodes()},
                              {"sim_seconds", run->sim_seconds()},
                              {"log", EpisodesFile(c.tracker, s)}});
      }
  }
  if (r.has_baselines) {
    j["baseline_episodes"] = r.baselines.options.episodes;
    for (const auto& cell : r.baselines.cells)
      j["baselines"][cell.behavior][cell.tracker] = LevelJson(cell.duration);
  }
  for (const auto& p : PaperTable2Rows())
    j["paper"]["table2"][p.behavior] = {{"naive_s", p.naive_s}, {"ekf_s", p.ekf_s}};
  j["paper"]["figure5"] = "learning starts near random, passes hand-coded, stays below always-hold";
  return j;
}

std::string FormatLearnTable(const LearnResult& r) {
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "Figure 5 (%s, %.3g simulated hours x %d seeds per tracker, window %d episodes): episode seconds\n",
                r.options.learner.c_str(), r.options.hours, r.options.seeds, r.params.window_episodes);
  out += buf;
  out += "tracker   start            final (95 % CI)    greedy final |  random  always-hold  hand-coded | paper: random  hold   hand\n";
  for (const auto& c : r.curves) {
    // a level, or "-" when the baselines were not run (--baseline-episodes 0)
    auto level = [&](const char* b, int width) {
      const CellResult* cell = r.has_baselines ? r.baselines.Find(b, c.tracker) : nullptr;
      char v[32];
      if (cell) std::snprintf(v, sizeof v, "%*.2f", width, cell->duration.mean);
      else std::snprintf(v, sizeof v, "%*s", width, "-");
      return std::string(v);
    };
    double pr = 0, ph = 0, pc = 0;
    for (const auto& p : PaperTable2Rows()) {
      const double v = c.tracker == "naive" ? p.naive_s : p.ekf_s;
      if (p.behavior == "random") pr = v;
      if (p.behavior == "always-hold") ph = v;
      if (p.behavior == "hand-coded") pc = v;
    }
    std::snprintf(buf, sizeof buf, "%-8s %6.2f +- %-5.2f  %6.2f +- %-5.2f   %8.2f     | %s %s %s |", c.tracker.c_str(),
                  c.start_level.mean, c.start_level.ci95, c.final_level.mean, c.final_level.ci95, c.greedy.mean,
                  level("random", 7).c_str(), level("always-hold", 11).c_str(), level("hand-coded", 11).c_str());
    out += buf;
    if (c.tracker == "naive" || c.tracker == "ekf") {
      std::snprintf(buf, sizeof buf, "  %12.2f %6.2f %6.2f", pr, ph, pc);
      out += buf;
    }
    out += "\n";
  }
  std::snprintf(buf, sizeof buf, "speed: %.0f simulated seconds in %.1f s wall = %.0fx real time on %d thread(s)%s\n",
                r.sim_seconds, r.wall_seconds, r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0.0,
                r.options.threads, r.complete ? "" : " (stopped early: incomplete)");
  out += buf;
  return out;
}

Status WriteLearnOutputs(const LearnResult& r, const std::vector<std::string>& overrides, const std::string& dir) {
  KA_RETURN_IF_ERROR(EnsureDirectory(dir));
  const std::filesystem::path d(dir);

  // the raw episodes of every run
  for (const auto& run : r.runs) {
    CsvBuilder csv;
    csv.Field("episode").Field("end_hours").Field("duration_s").Field("ended").Field("decisions").Field("pass_decisions");
    csv.EndRow();
    long long i = 0;
    for (const auto& e : run->history()) {
      csv.Field(i++).Field(e.end_h).Field(e.duration_s);
      csv.Field(keepaway::EndReasonName(static_cast<keepaway::EndReason>(e.reason)));
      csv.Field(e.decisions).Field(e.passes);
      csv.EndRow();
    }
    KA_RETURN_IF_ERROR(WriteFileAtomic((d / EpisodesFile(run->tracker(), run->seed_index())).string(), csv.text()));
  }

  // the curve: per tracker mean, low, high, then every seed
  CsvBuilder csv;
  csv.Field("hours");
  for (const auto& c : r.curves) csv.Field(c.tracker + "_mean_s").Field(c.tracker + "_low_s").Field(c.tracker + "_high_s");
  for (const auto& c : r.curves)
    for (int s = 0; s < r.options.seeds; ++s) csv.Field(c.tracker + "_seed" + std::to_string(s) + "_s");
  csv.EndRow();
  std::vector<std::vector<double>> seeds;
  for (const auto& c : r.curves)
    for (int s = 0; s < r.options.seeds; ++s)
      seeds.push_back(MovingAverage(r.Find(c.tracker, s)->history(), c.curve.hours, r.params.window_episodes));
  const std::size_t points = r.curves.empty() ? 0 : r.curves[0].curve.hours.size();
  for (std::size_t p = 0; p < points; ++p) {
    csv.Field(r.curves[0].curve.hours[p]);
    for (const auto& c : r.curves) {
      FieldOrEmpty(csv, c.curve.mean_s[p]);
      FieldOrEmpty(csv, c.curve.low_s[p]);
      FieldOrEmpty(csv, c.curve.high_s[p]);
    }
    for (const auto& v : seeds) FieldOrEmpty(csv, v[p]);
    csv.EndRow();
  }
  const std::string curve_csv = (d / "curve.csv").string();
  KA_RETURN_IF_ERROR(WriteFileAtomic(curve_csv, csv.text()));

  // Figure 5: one panel per tracker, the baselines as horizontal lines
  if (GnuplotAvailable() && points > 0) {
    Figure f;
    f.png_path = (d / "figure5.png").string();
    f.data_path = curve_csv;
    f.height_px = 380 * static_cast<int>(r.curves.size());
    for (std::size_t i = 0; i < r.curves.size(); ++i) {
      const TrackerCurve& c = r.curves[i];
      Panel p;
      p.title = "Figure 5: " + r.options.learner + " keepers, " + c.tracker + " ball localization (" +
                std::to_string(r.options.seeds) + " seeds, band: lowest to highest seed)";
      p.xlabel = "simulated training time (hours)";
      p.ylabel = "episode duration (s), moving average";
      p.xmin = 0;
      p.xmax = r.options.hours;
      p.errorband = true;
      p.lines.push_back({"learned (" + c.tracker + ")", 2 + 3 * static_cast<int>(i), "lines", TrackerColor(c.tracker), 2});
      if (r.has_baselines)
        for (const char* b : {"random", "always-hold", "hand-coded"})
          if (const CellResult* cell = r.baselines.Find(b, c.tracker)) p.hlines.emplace_back(b, cell->duration.mean);
      f.panels.push_back(p);
    }
    KA_RETURN_IF_ERROR(DrawFigure(f));
  }

  // the final policies, one per keeper of every run
  KA_RETURN_IF_ERROR(EnsureDirectory((d / "policies").string()));
  for (const auto& run : r.runs) {
    const auto ls = run->learners();
    for (std::size_t k = 0; k < ls.size(); ++k)
      KA_RETURN_IF_ERROR(rl::SavePolicy(
          (d / "policies" / PolicyFileName(run->tracker(), run->seed_index(), static_cast<int>(k))).string(), *ls[k]));
  }

  // the summary last: its presence says the run is complete
  KA_RETURN_IF_ERROR(WriteFileAtomic((d / "learn.txt").string(), FormatLearnTable(r)));
  const std::string json = LearnSummaryJson(r, overrides).dump(2) + "\n";
  return WriteFileAtomic((d / "summary.json").string(), json);
}

}  // namespace ka::exp
