// Writes `baselines` results: summary.json, episode logs, the histogram, the table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/io.h"
#include "exp/baselines.h"
#include "exp/plot.h"
#include "exp/track_output.h"

namespace ka::exp {

namespace {

constexpr double kHistBinS = 2.0;  // s, width of a histogram bin

double SpeedX(const BaselinesResult& r) { return r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0.0; }

nlohmann::json PassJson(const PassSummary& p) {
  return {{"kicks", p.kicks},
          {"received", p.received},
          {"received_by_intended", p.to_intended},
          {"intercepted", p.intercepted},
          {"out", p.out},
          {"stopped", p.stopped},
          {"ended", p.ended},
          {"success_rate", OrNull(p.kicks > 0, p.success_rate)},
          {"mean_skill_s", OrNull(p.kicks > 0, p.mean_skill_s)},
          {"mean_speed_mps", OrNull(p.kicks > 0, p.mean_speed_mps)},
          {"mean_distance_m", OrNull(p.kicks > 0, p.mean_distance_m)}};
}

std::string CellFile(const CellResult& c) { return "episodes_" + c.behavior + "_" + c.tracker + ".csv"; }

}  // namespace

nlohmann::json ContactJson(const keepaway::ContactCounts& c) {
  return {{"contact_robot_s", c.contact_robot_s},
          {"push_robot_s", c.push_robot_s},
          {"spells", c.spells},
          {"falls", c.falls},
          {"impact_falls", c.impact_falls},
          {"push_falls", c.push_falls},
          {"push_fall_rate_per_s", OrNull(c.push_robot_s > 0, c.push_fall_rate_per_s())},
          {"impact_fall_share", OrNull(c.spells > 0, c.impact_fall_share())}};
}

keepaway::ContactCounts ContactFromJson(const nlohmann::json& j) {
  keepaway::ContactCounts c;
  if (!j.is_object()) return c;
  c.contact_robot_s = j.value("contact_robot_s", 0.0);
  c.push_robot_s = j.value("push_robot_s", 0.0);
  c.spells = j.value("spells", 0LL);
  c.falls = j.value("falls", 0LL);
  c.impact_falls = j.value("impact_falls", 0LL);
  c.push_falls = j.value("push_falls", 0LL);
  return c;
}

nlohmann::json BaselinesSummaryJson(const BaselinesResult& r, const std::vector<std::string>& overrides) {
  nlohmann::json j = RunMetadata("baselines", r.options.seed, overrides);
  j["episodes"] = r.options.episodes;
  j["keepers"] = r.keepers;
  j["takers"] = r.takers;
  j["threads"] = r.options.threads;
  j["taker_tracker"] = r.options.taker_tracker;
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["speed_x_realtime"] = OrNull(r.wall_seconds > 0, SpeedX(r));
  j["speed_x_realtime_per_thread"] = OrNull(r.wall_seconds > 0, SpeedX(r) / std::max(1, r.options.threads));
  for (const auto& c : r.cells) {
    nlohmann::json& cell = j["table2"][c.behavior][c.tracker];
    cell["mean_s"] = c.duration.mean;
    cell["ci95_s"] = c.duration.ci95;
    cell["sd_s"] = c.duration.sd;
    cell["n"] = c.duration.n;
    cell["ended"] = {{"out", c.ended_out}, {"taken", c.ended_taken}, {"time", c.ended_time}};
    cell["decisions"] = c.decisions;
    cell["pass_decisions"] = c.pass_decisions;
    cell["kick_misses"] = c.kick_misses;
    cell["falls"] = c.falls;
    cell["passes"] = PassJson(c.passes);
    cell["keeper_ball_error_m"] = c.keeper_ball_error_m;
    cell["keeper_ball_unseen_fraction"] = c.keeper_ball_unseen;
    cell["heard_ball_cycles"] = c.heard_ball_cycles;
    cell["contact"] = ContactJson(c.contact);
    cell["log"] = CellFile(c);
  }
  for (const auto& b : r.options.behaviors) {
    const CellResult* naive = r.Find(b, "naive");
    const CellResult* ekf = r.Find(b, "ekf");
    if (naive && ekf) {
      j["table2"][b]["improvement_pct"] = ImprovementPct(naive->duration.mean, ekf->duration.mean);
      // paired by episode: both cells play the same starts
      const PairedChange pc = PairedImprovement(*naive, *ekf);
      j["table2"][b]["improvement_ci95_pct"] = OrNull(pc.n > 1, pc.ci95_pct);
    }
    // trackers beyond the paper's two, against naive
    for (const auto& t : r.options.trackers) {
      const CellResult* c = r.Find(b, t);
      if (naive && c && t != "naive" && t != "ekf")
        j["table2"][b][t]["improvement_over_naive_pct"] = ImprovementPct(naive->duration.mean, c->duration.mean);
    }
  }
  for (const auto& p : PaperTable2Rows())
    j["paper"]["table2"][p.behavior] = {{"naive_s", p.naive_s}, {"ekf_s", p.ekf_s}, {"improvement_pct", p.improvement_pct}};
  return j;
}

std::string FormatBaselinesTable(const BaselinesResult& r) {
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "Table II (%d vs %d, %d episodes per cell): mean episode length in seconds (95 %% CI)\n",
                r.keepers, r.takers, r.options.episodes);
  out += buf;
  out += "behavior      naive              ekf                improvement (paired CI) |  paper: naive   ekf    improvement\n";
  for (const auto& b : r.options.behaviors) {
    const CellResult* naive = r.Find(b, "naive");
    const CellResult* ekf = r.Find(b, "ekf");
    if (!naive || !ekf) continue;
    const PaperTable2* paper = nullptr;
    for (const auto& p : PaperTable2Rows())
      if (p.behavior == b) paper = &p;
    const PairedChange pc = PairedImprovement(*naive, *ekf);
    std::snprintf(buf, sizeof buf, "%-12s %6.2f +- %-6.2f   %6.2f +- %-6.2f   %+6.1f +- %4.1f %% |", b.c_str(),
                  naive->duration.mean, naive->duration.ci95, ekf->duration.mean, ekf->duration.ci95,
                  ImprovementPct(naive->duration.mean, ekf->duration.mean), pc.ci95_pct);
    out += buf;
    if (paper) {
      std::snprintf(buf, sizeof buf, "         %6.2f  %6.2f  %+6.1f %%", paper->naive_s, paper->ekf_s, paper->improvement_pct);
      out += buf;
    }
    out += "\n";
  }
  // trackers beyond the paper's two, against naive on the same episodes
  bool other = false;
  for (const auto& t : r.options.trackers) other = other || (t != "naive" && t != "ekf");
  if (other) {
    out += "\nother trackers (beyond the paper), against naive on the same episodes:\n";
    for (const auto& b : r.options.behaviors) {
      const CellResult* naive = r.Find(b, "naive");
      for (const auto& t : r.options.trackers) {
        if (t == "naive" || t == "ekf") continue;
        const CellResult* c = r.Find(b, t);
        if (!c) continue;
        std::snprintf(buf, sizeof buf, "%-12s %-12s %6.2f +- %-6.2f", b.c_str(), t.c_str(), c->duration.mean, c->duration.ci95);
        out += buf;
        if (naive) {
          std::snprintf(buf, sizeof buf, "   %+7.1f %%", ImprovementPct(naive->duration.mean, c->duration.mean));
          out += buf;
        }
        out += "\n";
      }
    }
  }
  out += "\ncell                  out  taken  time  decisions  passes: kicks  received  intercepted  out  skill_s  speed_mps  dist_m\n";
  for (const auto& c : r.cells) {
    const PassSummary& p = c.passes;
    std::snprintf(buf, sizeof buf, "%-12s %-6s %5lld %6lld %5lld %10lld %14lld %8.0f %% %10.0f %% %4lld %8.2f %10.2f %7.2f\n",
                  c.behavior.c_str(), c.tracker.c_str(), c.ended_out, c.ended_taken, c.ended_time, c.decisions, p.kicks,
                  100 * p.success_rate, p.kicks ? 100.0 * static_cast<double>(p.intercepted) / static_cast<double>(p.kicks) : 0.0,
                  p.out, p.mean_skill_s, p.mean_speed_mps, p.mean_distance_m);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "\nspeed: %.0f simulated seconds in %.1f s wall = %.0fx real time on %d thread(s) (%.0fx per thread)\n",
                r.sim_seconds, r.wall_seconds, SpeedX(r), r.options.threads, SpeedX(r) / std::max(1, r.options.threads));
  out += buf;
  return out;
}

Status WriteBaselinesOutputs(const BaselinesResult& r, const std::vector<std::string>& overrides, const std::string& dir) {
  KA_RETURN_IF_ERROR(EnsureDirectory(dir));
  const std::filesystem::path d(dir);

  // one episode log per cell (the 2D framework's .kwy columns, in seconds)
  for (const auto& c : r.cells) {
    CsvBuilder csv;
    csv.Field("episode").Field("start_s").Field("end_s").Field("duration_s").Field("ended").Field("decisions")
        .Field("pass_decisions").Field("kicks").Field("kick_misses").Field("falls");
    csv.EndRow();
    for (const auto& e : c.episodes) {
      csv.Field(e.episode).Field(e.start_s).Field(e.end_s).Field(e.duration_s).Field(keepaway::EndReasonName(e.reason));
      csv.Field(e.decisions).Field(e.pass_decisions).Field(e.kicks).Field(e.kick_misses).Field(e.falls);
      csv.EndRow();
    }
    KA_RETURN_IF_ERROR(WriteFileAtomic((d / CellFile(c)).string(), csv.text()));
  }

  // the histogram of episode durations: one column of counts per cell
  double longest = 0;
  for (const auto& c : r.cells)
    for (const auto& e : c.episodes) longest = std::max(longest, e.duration_s);
  const int bins = std::max(1, static_cast<int>(std::ceil(longest / kHistBinS)));
  CsvBuilder hist;
  hist.Field("duration_s");
  for (const auto& c : r.cells) hist.Field(c.behavior + "/" + c.tracker);
  hist.EndRow();
  std::vector<std::vector<long long>> counts(r.cells.size(), std::vector<long long>(static_cast<std::size_t>(bins), 0));
  for (std::size_t i = 0; i < r.cells.size(); ++i)
    for (const auto& e : r.cells[i].episodes)
      ++counts[i][static_cast<std::size_t>(std::min(bins - 1, static_cast<int>(e.duration_s / kHistBinS)))];
  for (int b = 0; b < bins; ++b) {
    hist.Field((b + 0.5) * kHistBinS);
    for (const auto& col : counts) hist.Field(col[static_cast<std::size_t>(b)]);
    hist.EndRow();
  }
  const std::string hist_csv = (d / "durations_histogram.csv").string();
  KA_RETURN_IF_ERROR(WriteFileAtomic(hist_csv, hist.text()));
  if (GnuplotAvailable()) {
    Figure f;
    f.png_path = (d / "durations_histogram.png").string();
    f.data_path = hist_csv;
    f.height_px = 350 * static_cast<int>(r.options.behaviors.size());
    for (const auto& b : r.options.behaviors) {
      Panel p;
      p.title = "episode durations: " + b;
      p.xlabel = "episode duration (s)";
      p.ylabel = "episodes";
      // the columns of this behaviour's cells
      for (std::size_t i = 0; i < r.cells.size(); ++i)
        if (r.cells[i].behavior == b)
          p.lines.push_back({r.cells[i].tracker, static_cast<int>(i) + 2, "histeps",
                             r.cells[i].tracker == "ekf" ? "#d62728" : "#1f77b4", 2});
      f.panels.push_back(p);
    }
    KA_RETURN_IF_ERROR(DrawFigure(f));
  }

  // the summary last: its presence says the run is complete
  const std::string json = BaselinesSummaryJson(r, overrides).dump(2) + "\n";
  KA_RETURN_IF_ERROR(WriteFileAtomic((d / "summary.json").string(), json));
  return WriteFileAtomic((d / "table2.txt").string(), FormatBaselinesTable(r));
}

}  // namespace ka::exp
