// `keepaway3d learn`: Figure 5, learning curves of SMDP Sarsa(lambda)
// keepers; --eval runs saved policies with learning and exploration off.
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "apps/commands.h"
#include "core/io.h"
#include "exp/learn.h"
#include "exp/track_output.h"
#include "rl/serialize.h"

namespace ka::apps {

namespace {

std::string Join(const std::vector<std::string>& v, const char* sep = ";") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// Runs the saved policies (one for every keeper, or one for all) greedily.
int Evaluate(const LoadedConfig& lc, const std::vector<std::string>& files, const exp::LearnOptions& lo, int episodes,
             const std::string& out, const MonitorLogOptions& mlog) {
  auto selection = MonitorLogSelection(mlog, "--episodes-to-log");
  if (!selection.ok()) return BadInput(selection.status());
  for (int ep : *selection)
    if (ep >= episodes)
      return BadInput("--episodes-to-log: episode " + std::to_string(ep) + " is not run (--episodes " +
                      std::to_string(episodes) + ")");
  std::vector<exp::EpisodeRecording> recordings;
  const int nk = lc.config.keepaway.keepers;
  if (files.size() != 1 && static_cast<int>(files.size()) != nk)
    return BadInput("--eval needs one policy file for every keeper (" + std::to_string(nk) + ") or one for all");
  nlohmann::json j = exp::RunMetadata("learn --eval", lo.seed, lc.overrides);
  j["episodes"] = episodes;
  j["policies"] = files;
  std::printf("evaluation of %zu policy file(s), learning and exploration off, %d episodes\n", files.size(), episodes);
  for (const auto& t : lo.trackers) {
    // a fresh copy of every policy per tracker
    std::vector<std::unique_ptr<rl::TileCodedLearner>> owned;
    for (int k = 0; k < nk; ++k) {
      auto p = rl::LoadPolicy(files[files.size() == 1 ? 0 : static_cast<std::size_t>(k)]);
      if (!p.ok()) return BadInput(p.status());
      owned.push_back(std::move(p).value());
    }
    std::vector<rl::TileCodedLearner*> ls;
    for (auto& l : owned) ls.push_back(l.get());
    auto r = exp::EvaluateLearners(lc.config, ls, t, lo.taker_tracker, episodes, lo.seed, *selection, &recordings);
    if (!r.ok()) return BadInput(r.status());
    j["eval"][t] = {{"mean_s", r->mean}, {"ci95_s", r->ci95}, {"n", r->n}};
    std::printf("%-8s %6.2f +- %.2f s\n", t.c_str(), r->mean, r->ci95);
  }
  if (Status s = EnsureDirectory(out); !s.ok()) return BadInput(s);
  if (Status s = WriteFileAtomic((std::filesystem::path(out) / "summary.json").string(), j.dump(2) + "\n"); !s.ok())
    return BadInput(s);
  if (!mlog.path.empty())
    if (Status s = exp::WriteMonitorRecordings(mlog.path, lc.config, recordings, true); !s.ok()) return BadInput(s);
  std::printf("outputs in %s\n", out.c_str());
  return 0;
}

// Fills the options a --resume did not give from the checkpoint's header, and
// names the first one given that disagrees with it.
Status TakeCheckpointOptions(CLI::App* cmd, exp::LearnOptions* lo, CommonOptions* opts) {
  auto h = exp::ReadLearnCheckpointHeader(lo->resume_path);
  if (!h.ok()) return h.status();
  auto given = [cmd](const char* name) { return cmd->get_option(name)->count() > 0; };
  auto refuse = [&](const std::string& what, const std::string& given_value, const std::string& had) {
    return Status::Error(lo->resume_path + ": " + what + " " + given_value + " disagrees with the checkpoint's " + had +
                         " (leave it out to resume with the checkpoint's)");
  };
  if (given("--hours") && lo->hours != h->hours)
    return refuse("--hours", FormatDouble(lo->hours), FormatDouble(h->hours));
  if (given("--seeds") && lo->seeds != h->seeds)
    return refuse("--seeds", std::to_string(lo->seeds), std::to_string(h->seeds));
  if (given("--seed") && lo->seed != h->seed) return refuse("--seed", std::to_string(lo->seed), std::to_string(h->seed));
  if (given("--learner") && lo->learner != h->learner) return refuse("--learner", lo->learner, h->learner);
  if (given("--tracker") && lo->trackers != h->trackers)
    return refuse("--tracker", Join(lo->trackers, " "), Join(h->trackers, " "));
  lo->hours = h->hours;
  lo->seeds = h->seeds;
  lo->seed = h->seed;
  lo->learner = h->learner;
  lo->trackers = h->trackers;
  lo->taker_tracker = h->taker_tracker;
  if (opts->config_file.empty() && opts->sets.empty()) {
    opts->sets = h->overrides;
  } else {
    auto lc = LoadConfig(*opts);
    if (!lc.ok()) return lc.status();
    if (lc->overrides != h->overrides)
      return refuse("the configuration", "[" + Join(lc->overrides) + "]", "[" + Join(h->overrides) + "]");
  }
  return Status::Ok();
}

}  // namespace

void RegisterLearn(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("learn", "Figure 5: SMDP Sarsa(lambda) keepers learning keepaway, per ball tracker");
  static CommonOptions opts;
  static exp::LearnOptions lo;
  static std::vector<std::string> eval_files;
  static int eval_episodes = 100;
  static MonitorLogOptions mlog;
  AddCommonOptions(cmd, &opts);
  AddMonitorLogOptions(cmd, &mlog, "--episodes-to-log");
  cmd->add_option("--hours", lo.hours, "simulated hours of play per learner")->capture_default_str();
  cmd->add_option("--seeds", lo.seeds, "independent learners per tracker")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", lo.seed, "root random seed")->capture_default_str();
  cmd->add_option("--threads", lo.threads, "worker threads (results do not depend on it)")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--tracker", lo.trackers, "keepers' ball trackers (default: naive ekf)");
  cmd->add_option("--learner", lo.learner, "sarsa (the paper's) or true-online-sarsa")->capture_default_str()
      ->check(CLI::IsMember({"sarsa", "true-online-sarsa"}));
  cmd->add_option("--baseline-episodes", lo.baseline_episodes, "episodes per cell of the random / always-hold / hand-coded levels")
      ->capture_default_str()->check(CLI::Range(0, 1000000));
  cmd->add_option("--checkpoint", lo.checkpoint_path, "write the whole learning state to FILE periodically");
  cmd->add_option("--checkpoint-every", lo.checkpoint_every_s, "wall seconds between checkpoints")->capture_default_str();
  cmd->add_option("--resume", lo.resume_path, "continue the run saved in a --checkpoint FILE");
  cmd->add_option("--eval", eval_files, "evaluate saved policy FILEs (one per keeper, or one for all) instead of learning");
  cmd->add_option("--episodes", eval_episodes, "episodes of an --eval")->capture_default_str()->check(CLI::Range(1, 10000000));
  cmd->callback([&ctx, cmd] {
    // --resume alone: the checkpoint knows its options; any given beside it must agree
    if (!lo.resume_path.empty()) {
      const Status s = TakeCheckpointOptions(cmd, &lo, &opts);
      if (!s.ok()) {
        ctx.exit_code = BadInput(s);
        return;
      }
    }
    auto lc = LoadConfig(opts);
    if (!lc.ok()) {
      ctx.exit_code = BadInput(lc.status());
      return;
    }
    if (!eval_files.empty()) {
      ctx.exit_code = Evaluate(*lc, eval_files, lo, eval_episodes, opts.out, mlog);
      return;
    }
    if (!mlog.path.empty() || !mlog.selection.empty()) {
      ctx.exit_code = BadInput("--monitor-log and --episodes-to-log go with --eval");
      return;
    }
    lo.overrides = lc->overrides;
    // progress on a terminal
    if (isatty(2))
      lo.progress = [](double f) {
        std::fprintf(stderr, "\rlearn: %5.1f %%", 100 * f);
        if (f >= 1) std::fprintf(stderr, "\n");
      };
    auto res = exp::RunLearn(lc->config, lo);
    if (!res.ok()) {
      ctx.exit_code = BadInput(res.status());
      return;
    }
    Status w = exp::WriteLearnOutputs(*res, lc->overrides, opts.out);
    if (!w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    std::printf("%s", exp::FormatLearnTable(*res).c_str());
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

}  // namespace ka::apps
