#include "exp/reproduce.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/io.h"
#include "core/version.h"
#include "exp/baselines.h"
#include "exp/learn.h"
#include "exp/stats.h"
#include "exp/track_experiment.h"
#include "exp/track_output.h"

namespace ka::exp {

namespace {

constexpr double kOnlineLambda = 0.9;  // 1, trace decay of the true online comparison, ours (a common choice; lambda 0 would make it Sarsa(0))

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

const TrackerSummary* FindTracker(const TrackResult& r, const std::string& name) {
  for (const auto& s : r.summary)
    if (s.name == name) return &s;
  return nullptr;
}

double Level(const BaselinesResult& b, const std::string& behavior, const std::string& tracker) {
  const CellResult* c = b.Find(behavior, tracker);
  return c ? c->duration.mean : 0.0;
}

std::string Join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// One learning experiment into `dir`, its summary returned.
Result<LearnResult> Learn(const Config& c, const ReproduceOptions& o, const std::string& learner, double hours,
                          int seeds, const BaselinesResult* baselines, const std::vector<std::string>& overrides,
                          const std::string& dir, const std::string& label) {
  LearnOptions lo;
  lo.hours = hours;
  lo.seeds = seeds;
  lo.seed = o.seed;
  lo.threads = o.threads;
  lo.learner = learner;
  lo.baseline_episodes = baselines ? 0 : 1;
  if (o.progress)
    lo.progress = [&o, label, last = -1](double f) mutable {
      const int pct = static_cast<int>(100 * f);
      if (pct / 10 != last / 10) o.progress(label + ": " + std::to_string(pct) + " %");
      last = pct;
    };
  auto r = RunLearn(c, lo, baselines);
  if (!r.ok()) return r.status();
  KA_RETURN_IF_ERROR(WriteLearnOutputs(*r, overrides, dir));
  return r;
}

// The Figure 5 table rows of one learning result.
std::string CurveRows(const LearnResult& r) {
  std::string s = "| tracker | start (first window) | final (last window, 95 % CI) | final, seeds lowest to highest | "
                  "greedy final policy | random | always-hold | hand-coded | beats hand-coded | beats always-hold |\n"
                  "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.curves) {
    const double hc = Level(r.baselines, "hand-coded", c.tracker), ah = Level(r.baselines, "always-hold", c.tracker);
    std::string seeds = "-";
    if (!c.final_per_seed.empty()) seeds = Fmt("%.2f", c.final_seeds.min) + " to " + Fmt("%.2f", c.final_seeds.max);
    s += "| " + c.tracker + " | " + Fmt("%.2f", c.start_level.mean) + " | " + Fmt("%.2f", c.final_level.mean) +
         " ± " + Fmt("%.2f", c.final_level.ci95) + " | " + seeds + " | " + Fmt("%.2f", c.greedy.mean) + " | " +
         Fmt("%.2f", Level(r.baselines, "random", c.tracker)) + " | " + Fmt("%.2f", ah) + " | " + Fmt("%.2f", hc) +
         " | " + (c.final_level.mean > hc ? "yes" : "no") + " | " + (c.final_level.mean > ah ? "yes" : "no") + " |\n";
  }
  return s;
}

}  // namespace

ReproducePlan MakePlan(bool quick) {
  ReproducePlan p;
  if (quick) {
    p.track_runs = 5;
    p.track_seeds = 2;
    p.baseline_episodes = 40;
    p.learn_hours = 1;
    p.learn_seeds = 2;
    p.extra_hours = 0.5;
    p.extra_seeds = 1;
  }
  return p;
}

const std::vector<std::string>& ImprovedPassOverrides() {
  // a faster, better aligned, stronger kick (docs/reproduce.md)
  static const std::vector<std::string> v = {
      "robot.kick_duration_s=0.6",      "robot.kick_contact_s=0.3",     "robot.kick_direction_sd_rad=0.035",
      "robot.kick_distance_sd=0.08",    "robot.kick_max_distance_m=7",  "robot.kick_fall_probability=0.01",
      "robot.kick_fall_after_contact_s=0.15"};
  return v;
}

Status RunReproduce(const Config& c, const std::vector<std::string>& overrides, const ReproduceOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const ReproducePlan plan = MakePlan(o.quick);
  const std::filesystem::path d(o.out);
  // the improved pass's configuration, refused before any work if it does not hold
  Config better = c;
  std::vector<std::string> better_overrides = overrides;
  auto applied = ApplyOverrides(better, "", ImprovedPassOverrides());
  if (!applied.ok()) return applied.status();
  better_overrides.insert(better_overrides.end(), applied->begin(), applied->end());

  KA_RETURN_IF_ERROR(EnsureDirectory(o.out));
  auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };

  // Table I and Figures 1-2
  say("track: " + std::to_string(plan.track_runs) + " runs x " + std::to_string(plan.track_seeds) + " seeds");
  TrackOptions to;
  to.runs = plan.track_runs;
  to.seeds = plan.track_seeds;
  to.seed = o.seed;
  to.threads = o.threads;
  auto track = RunTrackExperiment(c, to);
  if (!track.ok()) return track.status();
  KA_RETURN_IF_ERROR(WriteTrackOutputs(*track, overrides, (d / "track").string(), ""));

  // Table II
  say("baselines: " + std::to_string(plan.baseline_episodes) + " episodes per cell");
  BaselinesOptions bo;
  bo.episodes = plan.baseline_episodes;
  bo.seed = o.seed;
  bo.threads = o.threads;
  auto base = RunBaselines(c, bo);
  if (!base.ok()) return base.status();
  KA_RETURN_IF_ERROR(WriteBaselinesOutputs(*base, overrides, (d / "baselines").string()));

  // Figure 5, then the two experiments beyond the paper
  auto learn = Learn(c, o, "sarsa", plan.learn_hours, plan.learn_seeds, &*base, overrides, (d / "learn").string(), "learn");
  if (!learn.ok()) return learn.status();
  // with lambda = 0 true online Sarsa is exactly Sarsa(0): it is compared with traces on
  Config online_c = c;
  online_c.learn.sarsa.lambda = kOnlineLambda;
  auto online = Learn(online_c, o, "true-online-sarsa", plan.extra_hours, plan.extra_seeds, &*base, overrides,
                      (d / "learn_true_online").string(), "learn true-online-sarsa");
  if (!online.ok()) return online.status();
  say("baselines with the improved pass");
  auto better_base = RunBaselines(better, bo);
  if (!better_base.ok()) return better_base.status();
  KA_RETURN_IF_ERROR(WriteBaselinesOutputs(*better_base, better_overrides, (d / "baselines_improved_pass").string()));
  auto improved = Learn(better, o, "sarsa", plan.extra_hours, plan.extra_seeds, &*better_base, better_overrides,
                        (d / "learn_improved_pass").string(), "learn improved pass");
  if (!improved.ok()) return improved.status();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // summary.json: the three summaries and the extras
  nlohmann::json j = RunMetadata("reproduce", o.seed, overrides);
  j["quick"] = o.quick;
  j["wall_seconds"] = wall;
  j["track"] = TrackSummaryJson(*track, overrides);
  j["baselines"] = BaselinesSummaryJson(*base, overrides);
  j["learn"] = LearnSummaryJson(*learn, overrides);
  j["beyond"]["true_online_sarsa"] = LearnSummaryJson(*online, overrides);
  j["beyond"]["improved_pass"]["overrides"] = ImprovedPassOverrides();
  j["beyond"]["improved_pass"]["baselines"] = BaselinesSummaryJson(*better_base, better_overrides);
  j["beyond"]["improved_pass"]["learn"] = LearnSummaryJson(*improved, better_overrides);

  // REPORT.md
  std::string md;
  md += "# keepaway3d reproduce report\n\n";
  md += std::string("Version ") + kVersion + " (source revision " + SourceRevision() +
        (SourceModified() ? ", with uncommitted changes" : "") + "), seed " + std::to_string(o.seed) + ", " + (o.quick ? "**quick**" : "full") +
        " version, " + std::to_string(o.threads) + " threads, " + Fmt("%.0f", wall) + " s wall. Configuration overrides: " +
        (overrides.empty() ? std::string("none") : "`" + Join(overrides, "`, `") + "`") + ".\n\n";
  md += "Sizes: Table I " + std::to_string(plan.track_seeds) + " seeds x " + std::to_string(plan.track_runs) +
        " runs (paper: 15 runs); Table II " +
        std::to_string(plan.baseline_episodes) + " episodes per cell; Figure 5 " + Fmt("%g", plan.learn_hours) +
        " simulated hours x " + std::to_string(plan.learn_seeds) + " seeds per tracker; the experiments beyond the paper " +
        Fmt("%g", plan.extra_hours) + " h x " + std::to_string(plan.extra_seeds) +
        " seeds. These sizes keep the full version under 15 minutes on 2 cores (docs/reproduce.md).\n\n";
  md += "Rerun: `keepaway3d reproduce --out out" + std::string(o.quick ? " --quick" : "") + " --seed " +
        std::to_string(o.seed) + "`; each part alone: `keepaway3d track --runs " + std::to_string(plan.track_runs) + " --seeds " + std::to_string(plan.track_seeds) +
        "`, `keepaway3d baselines --episodes " + std::to_string(plan.baseline_episodes) + "`, `keepaway3d learn --hours " +
        Fmt("%g", plan.learn_hours) + " --seeds " + std::to_string(plan.learn_seeds) + " --baseline-episodes " +
        std::to_string(plan.baseline_episodes) + "` (all with `--seed " + std::to_string(o.seed) + "`).\n\n";

  // Table I
  const TrackerSummary* naive = FindTracker(*track, "naive");
  const TrackerSummary* ekf = FindTracker(*track, "ekf");
  md += "## Table I: ball localization error (m)\n\nPooled over " + std::to_string(plan.track_seeds) + " seeds x " +
        std::to_string(plan.track_runs) + " runs; the improvement's spread is over the seeds (mean +- 95 % CI, lowest "
        "and highest seed).\n\n| axis | ours naive | ours EKF | ours improvement | over seeds | paper naive | "
        "paper EKF | paper improvement |\n|---|---|---|---|---|---|---|---|\n";
  if (naive && ekf) {
    auto row = [&](const char* axis, double n, double e, double pn, double pe, double pi) {
      const Spread sp = SpreadOf(Table1ImprovementsOverSeeds(*track, axis[0] == 'x'));
      std::string spread = "-";
      if (sp.mean_ci.n > 1)
        spread = Fmt("%.1f", sp.mean_ci.mean) + " ± " + Fmt("%.1f %%", sp.mean_ci.ci95) + " (" + Fmt("%.0f", sp.min) +
                 " to " + Fmt("%.0f %%", sp.max) + ")";
      md += std::string("| ") + axis + " | " + Fmt("%.3f", n) + " | " + Fmt("%.3f", e) + " | " +
            Fmt("%.1f %%", n > 0 ? 100 * (n - e) / n : 0) + " | " + spread + " | " + Fmt("%.3f", pn) + " | " +
            Fmt("%.3f", pe) + " | " + Fmt("%.1f %%", pi) + " |\n";
    };
    row("x", naive->mae_x_m, ekf->mae_x_m, PaperTable1::kNaiveX, PaperTable1::kEkfX, PaperTable1::kImprX);
    row("y", naive->mae_y_m, ekf->mae_y_m, PaperTable1::kNaiveY, PaperTable1::kEkfY, PaperTable1::kImprY);
  }
  md += "\nFigures 1-2: [track/fig1_ball_x.png](track/fig1_ball_x.png), [track/fig2_ball_y.png](track/fig2_ball_y.png). "
        "Every tracker: track/summary.json. Why our errors differ from the paper's: docs/table1.md.\n\n";

  // Table II
  md += "## Table II: mean episode length (s)\n\nMeans ± 95 % CI over the episodes; the improvement's CI pairs the "
        "naive and EKF cells episode by episode (both play the same starts).\n\n| behavior | ours naive | ours EKF | "
        "ours improvement | paper naive | paper EKF | paper improvement |\n|---|---|---|---|---|---|---|\n";
  for (const auto& p : PaperTable2Rows()) {
    const CellResult* n = base->Find(p.behavior, "naive");
    const CellResult* e = base->Find(p.behavior, "ekf");
    if (!n || !e) continue;
    md += "| " + p.behavior + " | " + Fmt("%.2f", n->duration.mean) + " ± " + Fmt("%.2f", n->duration.ci95) + " | " +
          Fmt("%.2f", e->duration.mean) + " ± " + Fmt("%.2f", e->duration.ci95) + " | " +
          Fmt("%+.1f", ImprovementPct(n->duration.mean, e->duration.mean)) + " ± " +
          Fmt("%.1f %%", PairedImprovement(*n, *e).ci95_pct) + " | " + Fmt("%.2f", p.naive_s) + " | " +
          Fmt("%.2f", p.ekf_s) + " | " + Fmt("%+.1f %%", p.improvement_pct) + " |\n";
  }
  md += "\nHistogram: [baselines/durations_histogram.png](baselines/durations_histogram.png); why our levels differ: "
        "docs/keepaway.md.\n\n";

  // Figure 5
  md += "## Figure 5: learning keepaway with SMDP Sarsa(λ)\n\nThe paper: learning starts near random, passes hand-coded, "
        "stays below always-hold. Ours (episode seconds; start and final are " +
        std::to_string(c.learn.window_episodes) + "-episode windows pooled over the seeds):\n\n" + CurveRows(*learn);
  md += "\n![Figure 5](learn/figure5.png)\n\nCurve data: learn/curve.csv; every episode: learn/episodes_*.csv; the "
        "policies: learn/policies/. Notes: docs/figure5.md.\n\n";

  // beyond the paper
  md += "## Beyond the paper\n\n### An improved pass skill\n\nThe paper concludes that a reliable pass would let "
        "learning beat always-hold. Overrides (a faster, better aligned, stronger kick): `" +
        Join(ImprovedPassOverrides(), "`, `") + "`. Baselines and learning rerun with them:\n\n" + CurveRows(*improved);
  md += "\n![improved pass](learn_improved_pass/figure5.png)\n\n### True online Sarsa(λ)\n\nThe same task and paper "
        "parameters but λ = " + Fmt("%g", kOnlineLambda) + " with true online Sarsa(λ) (van Seijen et al. 2016; with λ = 0 it is "
        "exactly the paper's Sarsa(0)):\n\n" + CurveRows(*online);
  md += "\n![true online](learn_true_online/figure5.png)\n\n";
  md += "## Honest notes\n\n- Our levels come from the embedded simulator, not SimSpark; absolute seconds differ from "
        "the paper's (docs/keepaway.md, docs/table1.md).\n- The final learned level is read off the learning curve, "
        "with exploration on (ε = 0.01) as in the paper; the greedy column evaluates the final policies on the baselines' "
        "episodes with learning and exploration off.\n- With few seeds the band across seeds (Figure 5) is wide; the "
        "CIs above are over episodes.\n";

  KA_RETURN_IF_ERROR(WriteFileAtomic((d / "REPORT.md").string(), md));
  return WriteFileAtomic((d / "summary.json").string(), j.dump(2) + "\n");
}

}  // namespace ka::exp
