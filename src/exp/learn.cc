#include "exp/learn.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>

#include "core/io.h"
#include "exp/keepaway_episode.h"
#include "exp/parallel.h"
#include "keepaway/policy.h"
#include "keepaway/state.h"
#include "rl/serialize.h"
#include "track/factory.h"

namespace ka::exp {

namespace {

// Random streams of a learning run, fixed numbers (docs/figure5.md).
constexpr std::uint64_t kStreamRuns = 31;     // the runs' episode seeds
constexpr std::uint64_t kStreamExplore = 32;  // the keepers' exploration
constexpr std::uint32_t kLearnFormat = 2;     // version of the checkpoint payload below (2: the overrides listed)
constexpr std::string_view kLearnMagic = "keepaway3d-learn";

// A learner deciding for one keeper with its own exploration stream (the
// episode's stream is ignored, so exploration continues across episodes).
class ExploringPolicy final : public keepaway::KeeperPolicy {
 public:
  ExploringPolicy(rl::SmdpLearner& l, Rng& rng) : l_(&l), rng_(&rng) {}
  std::string_view name() const override { return l_->kind(); }
  int StartEpisode(std::span<const double> s, Rng&) override { return l_->StartEpisode(s, *rng_); }
  int Step(double r, std::span<const double> s, Rng&) override { return l_->Step(r, s, *rng_); }
  void EndEpisode(double r) override {
    if (l_->in_episode()) l_->EndEpisode(r);
  }

 private:
  rl::SmdpLearner* l_;
  Rng* rng_;
};

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The run's options that a checkpoint must match.
void WriteHeader(rl::ByteWriter& w, const LearnOptions& o) {
  w.Str(kLearnMagic);
  w.U32(kLearnFormat);
  w.F64(o.hours);
  w.I32(o.seeds);
  w.U64(o.seed);
  w.Str(o.learner);
  w.Str(o.taker_tracker);
  w.I32(static_cast<std::int32_t>(o.trackers.size()));
  for (const auto& t : o.trackers) w.Str(t);
  w.I32(static_cast<std::int32_t>(o.overrides.size()));
  for (const auto& v : o.overrides) w.Str(v);
}

Result<LearnCheckpointHeader> ParseHeader(rl::ByteReader& r, std::string_view name) {
  const std::string where(name);
  if (r.Str() != kLearnMagic || !r.ok()) return Status::Error(where + ": not a keepaway3d learn checkpoint");
  if (const std::uint32_t v = r.U32(); v != kLearnFormat)
    return Status::Error(where + ": learn checkpoint format " + std::to_string(v) + " is not supported");
  LearnCheckpointHeader h;
  h.hours = r.F64();
  h.seeds = r.I32();
  h.seed = r.U64();
  h.learner = r.Str();
  h.taker_tracker = r.Str();
  h.trackers.resize(static_cast<std::size_t>(std::clamp(r.I32(), 0, 64)));
  for (auto& t : h.trackers) t = r.Str();
  h.overrides.resize(static_cast<std::size_t>(std::clamp(r.I32(), 0, 100000)));
  for (auto& v : h.overrides) v = r.Str();
  if (!r.ok()) return Status::Error(where + ": " + r.error());
  return h;
}

// Names the first option that differs from the checkpoint's.
Status CheckHeader(rl::ByteReader& r, const LearnOptions& o, std::string_view name) {
  const std::string where(name);
  auto h = ParseHeader(r, name);
  if (!h.ok()) return h.status();
  auto differs = [&](const std::string& what, const std::string& had) {
    return Status::Error(where + ": the checkpoint was written with " + what + " " + had + "; resume with the same options");
  };
  if (h->hours != o.hours) return differs("--hours", FormatDouble(h->hours));
  if (h->seeds != o.seeds) return differs("--seeds", std::to_string(h->seeds));
  if (h->seed != o.seed) return differs("--seed", std::to_string(h->seed));
  if (h->learner != o.learner) return differs("--learner", h->learner);
  if (h->taker_tracker != o.taker_tracker) return differs("taker tracker", h->taker_tracker);
  if (h->trackers != o.trackers) return differs("a different --tracker list", "");
  if (h->overrides != o.overrides) {
    std::string had;
    for (const auto& v : h->overrides) had += (had.empty() ? "" : ";") + v;
    return differs("the configuration overrides", "[" + had + "]");
  }
  return Status::Ok();
}

// The checkpoint file: the header and every run's sealed state.
std::string ComposeCheckpoint(const LearnOptions& o, const std::vector<std::unique_ptr<LearnRun>>& runs,
                              const std::vector<std::string>& blobs) {
  rl::ByteWriter w;
  WriteHeader(w, o);
  w.I32(static_cast<std::int32_t>(runs.size()));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    w.Str(runs[i]->tracker());
    w.I32(runs[i]->seed_index());
    w.Str(blobs[i]);
  }
  return rl::Seal(rl::FileKind::kCheckpoint, w.bytes());
}

Status RestoreCheckpoint(const LearnOptions& o, std::vector<std::unique_ptr<LearnRun>>& runs) {
  const std::string& path = o.resume_path;
  auto file = ReadFile(path);
  if (!file.ok()) return file.status();
  auto payload = rl::Unseal(*file, rl::FileKind::kCheckpoint, path);
  if (!payload.ok()) return payload.status();
  rl::ByteReader r(*payload);
  KA_RETURN_IF_ERROR(CheckHeader(r, o, path));
  const int n = r.I32();
  if (!r.ok() || n != static_cast<int>(runs.size()))
    return Status::Error(path + ": the checkpoint holds " + std::to_string(n) + " runs, expected " +
                         std::to_string(runs.size()));
  for (auto& run : runs) {
    const std::string tracker = r.Str();
    const int s = r.I32();
    const std::string blob = r.Str();
    if (!r.ok()) return Status::Error(path + ": " + r.error());
    if (tracker != run->tracker() || s != run->seed_index())
      return Status::Error(path + ": the checkpoint's runs are not this run's");
    KA_RETURN_IF_ERROR(run->Restore(blob, path));
  }
  if (!r.at_end()) return Status::Error(path + ": trailing bytes after the last run");
  return Status::Ok();
}

}  // namespace

Result<LearnCheckpointHeader> ReadLearnCheckpointHeader(const std::string& path) {
  auto file = ReadFile(path);
  if (!file.ok()) return file.status();
  auto payload = rl::Unseal(*file, rl::FileKind::kCheckpoint, path);
  if (!payload.ok()) return payload.status();
  rl::ByteReader r(*payload);
  return ParseHeader(r, path);
}

std::uint64_t RunSeed(std::uint64_t seed, int seed_index) {
  return Rng(seed).Split(kStreamRuns).Split(static_cast<std::uint64_t>(seed_index)).NextU64();
}

Result<std::unique_ptr<LearnRun>> LearnRun::Create(const Config& c, const LearnOptions& o, const std::string& tracker,
                                                   int seed_index) {
  std::unique_ptr<LearnRun> run(new LearnRun(c, o));
  run->tracker_ = tracker;
  run->seed_index_ = seed_index;
  run->run_seed_ = RunSeed(o.seed, seed_index);
  run->target_s_ = o.hours * 3600.0;
  const int nk = c.keepaway.keepers;
  // one learner and one exploration stream per keeper
  const Rng explore = Rng(o.seed).Split(kStreamExplore).Split(static_cast<std::uint64_t>(seed_index));
  for (int k = 0; k < nk; ++k) {
    auto l = rl::MakeLearner(o.learner, c.learn.sarsa, KeepawayTileVariables(c.keepaway, c.learn), keepaway::NumActions(nk));
    if (!l.ok()) return l.status();
    run->learners_.push_back(std::move(l).value());
    run->explore_.push_back(explore.Split(static_cast<std::uint64_t>(k)));
  }
  return run;
}

std::vector<rl::TileCodedLearner*> LearnRun::learners() const {
  std::vector<rl::TileCodedLearner*> v;
  for (const auto& l : learners_) v.push_back(l.get());
  return v;
}

Status LearnRun::PlayEpisode() {
  // the keepers' policies on this run's learners and streams
  std::vector<ExploringPolicy> owned;
  owned.reserve(learners_.size());
  for (std::size_t k = 0; k < learners_.size(); ++k) owned.emplace_back(*learners_[k], explore_[k]);
  std::vector<keepaway::KeeperPolicy*> policies;
  for (auto& p : owned) policies.push_back(&p);

  // episode i of the run: the baselines' derivation from the run's seed
  const KeepawayEpisodeSpec spec{static_cast<int>(history_.size()), run_seed_, tracker_, o_->taker_tracker};
  auto r = RunKeepawayEpisode(*c_, spec, policies);
  if (!r.ok()) return r.status();
  sim_s_ += r->duration_s;
  history_.push_back({sim_s_ / 3600.0, r->duration_s, static_cast<int>(r->reason), static_cast<int>(r->decisions),
                      static_cast<int>(r->pass_decisions)});
  return Status::Ok();
}

std::string LearnRun::Encode() const {
  // the history and the simulated time as the checkpoint's own bytes
  rl::ByteWriter extra;
  extra.F64(sim_s_);
  extra.U64(history_.size());
  for (const auto& e : history_) {
    extra.F64(e.end_h);
    extra.F64(e.duration_s);
    extra.I32(e.reason);
    extra.I32(e.decisions);
    extra.I32(e.passes);
  }
  std::vector<const rl::TileCodedLearner*> ls;
  for (const auto& l : learners_) ls.push_back(l.get());
  std::vector<Rng::State> rngs;
  for (const auto& r : explore_) rngs.push_back(r.state());
  return rl::EncodeCheckpoint(ls, rngs, extra.bytes());
}

Status LearnRun::Restore(std::string_view bytes, std::string_view name) {
  const std::string where = std::string(name) + " (" + tracker_ + " seed " + std::to_string(seed_index_) + ")";
  auto cp = rl::DecodeCheckpoint(bytes, where);
  if (!cp.ok()) return cp.status();
  if (cp->learners.size() != learners_.size() || cp->rngs.size() != explore_.size())
    return Status::Error(where + ": the checkpoint holds " + std::to_string(cp->learners.size()) +
                         " learners, expected " + std::to_string(learners_.size()));
  for (const auto& l : cp->learners)
    if (l->kind() != learners_[0]->kind() || l->num_vars() != learners_[0]->num_vars() ||
        l->num_actions() != learners_[0]->num_actions() ||
        l->coder().num_features() != learners_[0]->coder().num_features())
      return Status::Error(where + ": a learner does not fit this configuration");

  // the history, which must be consistent with the simulated time
  rl::ByteReader r(cp->extra);
  const double sim_s = r.F64();
  const std::uint64_t n = r.U64();
  if (!r.ok() || n > cp->extra.size()) return Status::Error(where + ": bad history");
  std::vector<EpisodePoint> h(static_cast<std::size_t>(n));
  for (auto& e : h) {
    e.end_h = r.F64();
    e.duration_s = r.F64();
    e.reason = r.I32();
    e.decisions = r.I32();
    e.passes = r.I32();
  }
  if (!r.ok() || !r.at_end()) return Status::Error(where + ": bad history" + (r.ok() ? "" : ": " + r.error()));
  if (!std::isfinite(sim_s) || sim_s < 0 || (!h.empty() && h.back().end_h != sim_s / 3600.0))
    return Status::Error(where + ": the history does not match the simulated time");

  learners_ = std::move(cp->learners);
  for (std::size_t k = 0; k < explore_.size(); ++k) explore_[k].set_state(cp->rngs[k]);
  history_ = std::move(h);
  sim_s_ = sim_s;
  return Status::Ok();
}

std::vector<double> MovingAverage(const std::vector<EpisodePoint>& h, const std::vector<double>& grid, int window) {
  // prefix sums in episode order: the same bits every time
  std::vector<double> prefix(h.size() + 1, 0.0);
  for (std::size_t i = 0; i < h.size(); ++i) prefix[i + 1] = prefix[i] + h[i].duration_s;
  std::vector<double> out;
  out.reserve(grid.size());
  for (double x : grid) {
    const auto end = static_cast<std::size_t>(
        std::upper_bound(h.begin(), h.end(), x, [](double v, const EpisodePoint& e) { return v < e.end_h; }) - h.begin());
    const std::size_t begin = end > static_cast<std::size_t>(window) ? end - static_cast<std::size_t>(window) : 0;
    out.push_back(end == 0 ? std::numeric_limits<double>::quiet_NaN()
                           : (prefix[end] - prefix[begin]) / static_cast<double>(end - begin));
  }
  return out;
}

const LearnRun* LearnResult::Find(const std::string& tracker, int seed_index) const {
  for (const auto& r : runs)
    if (r->tracker() == tracker && r->seed_index() == seed_index) return r.get();
  return nullptr;
}

const TrackerCurve* LearnResult::FindCurve(const std::string& tracker) const {
  for (const auto& c : curves)
    if (c.tracker == tracker) return &c;
  return nullptr;
}

Result<MeanCi> EvaluateLearners(const Config& c, std::span<rl::TileCodedLearner* const> learners,
                                const std::string& tracker, const std::string& taker_tracker, int episodes,
                                std::uint64_t seed, const std::vector<int>& episodes_to_log,
                                std::vector<EpisodeRecording>* recordings) {
  if (static_cast<int>(learners.size()) != c.keepaway.keepers)
    return Status::Error("one policy per keeper is needed (" + std::to_string(c.keepaway.keepers) + ")");
  // learning and exploration off, to be restored
  std::vector<std::pair<bool, double>> saved;
  std::vector<keepaway::LearnerPolicy> owned;
  owned.reserve(learners.size());
  for (auto* l : learners) {
    saved.emplace_back(l->learning(), l->epsilon());
    l->SetLearning(false);
    l->SetEpsilon(0.0);
    owned.emplace_back(*l);
  }
  std::vector<keepaway::KeeperPolicy*> policies;
  for (auto& p : owned) policies.push_back(&p);

  // the baselines' episodes 0..n-1 of `seed`
  std::vector<double> d;
  Status status = Status::Ok();
  for (int i = 0; i < episodes && status.ok(); ++i) {
    const bool record = recordings && std::find(episodes_to_log.begin(), episodes_to_log.end(), i) != episodes_to_log.end();
    if (record)
      recordings->emplace_back(c, "learned " + tracker + " episode " + std::to_string(i) + ", seed " + std::to_string(seed));
    auto r = RunKeepawayEpisode(c, {i, seed, tracker, taker_tracker}, policies, nullptr,
                                record ? &recordings->back() : nullptr);
    if (r.ok()) d.push_back(r->duration_s);
    else status = r.status();
  }
  for (std::size_t k = 0; k < learners.size(); ++k) {
    learners[k]->SetLearning(saved[k].first);
    learners[k]->SetEpsilon(saved[k].second);
  }
  if (!status.ok()) return status;
  return Summarize(d);
}

Result<LearnResult> RunLearn(const Config& c, const LearnOptions& o, const BaselinesResult* baselines) {
  // refuse bad input before running anything
  if (!(o.hours > 0) || !std::isfinite(o.hours)) return Status::Error("--hours must be positive");
  if (o.seeds < 1) return Status::Error("--seeds must be at least 1");
  if (o.threads < 1) return Status::Error("--threads must be at least 1");
  if (o.trackers.empty()) return Status::Error("--tracker needs at least one tracker");
  if (!(o.checkpoint_every_s > 0)) return Status::Error("--checkpoint-every must be positive");
  KA_RETURN_IF_ERROR(c.Validate());
  KA_RETURN_IF_ERROR(c.Validate());
  KA_RETURN_IF_ERROR(c.learn.Validate());
  for (const auto& t : o.trackers) KA_RETURN_IF_ERROR(track::MakeTracker(t, c.track).status());
  KA_RETURN_IF_ERROR(track::MakeTracker(o.taker_tracker, c.track).status());
  for (std::size_t i = 0; i < o.trackers.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (o.trackers[i] == o.trackers[j]) return Status::Error("--tracker " + o.trackers[i] + " is given twice");

  LearnResult res;
  res.options = o;
  res.params = c.learn;
  for (const auto& t : o.trackers)
    for (int s = 0; s < o.seeds; ++s) {
      auto run = LearnRun::Create(c, o, t, s);
      if (!run.ok()) return run.status();
      res.runs.push_back(std::move(run).value());
    }
  if (!o.resume_path.empty()) KA_RETURN_IF_ERROR(RestoreCheckpoint(o, res.runs));

  // checkpoint slots: each run's latest state at an episode boundary
  const auto t0 = std::chrono::steady_clock::now();
  const int jobs = static_cast<int>(res.runs.size());
  std::vector<std::string> blobs(static_cast<std::size_t>(jobs));
  const bool checkpoint = !o.checkpoint_path.empty();
  if (checkpoint)
    for (int i = 0; i < jobs; ++i) blobs[static_cast<std::size_t>(i)] = res.runs[static_cast<std::size_t>(i)]->Encode();
  std::mutex mu;
  std::condition_variable cv;
  bool dirty = checkpoint, stop = false;
  Status write_status = Status::Ok();
  auto write = [&](std::unique_lock<std::mutex>& lock) {
    std::string file = ComposeCheckpoint(o, res.runs, blobs);
    dirty = false;
    lock.unlock();
    Status s = WriteFileAtomic(o.checkpoint_path, file);
    lock.lock();
    if (!s.ok() && write_status.ok()) write_status = s;
  };
  // the writer: at most checkpoint_every_s / 2 after a run's snapshot
  std::thread writer;
  if (checkpoint)
    writer = std::thread([&] {
      std::unique_lock<std::mutex> lock(mu);
      while (!stop) {
        cv.wait_for(lock, std::chrono::duration<double>(o.checkpoint_every_s / 2));
        if (dirty && !stop) write(lock);
      }
    });

  // every run is an independent job
  double total_s = 0, last_progress = -1;
  const double target_s = o.hours * 3600.0 * jobs;
  for (const auto& r : res.runs) total_s += r->sim_seconds();
  std::vector<Status> status(static_cast<std::size_t>(jobs));
  ParallelFor(jobs, o.threads, [&](int j) {
    LearnRun& run = *res.runs[static_cast<std::size_t>(j)];
    auto snap = std::chrono::steady_clock::now();
    for (long long played = 0; !run.done() && (o.stop_after_episodes < 0 || played < o.stop_after_episodes); ++played) {
      const double before = run.sim_seconds();
      if (Status s = run.PlayEpisode(); !s.ok()) {
        status[static_cast<std::size_t>(j)] = s;
        return;
      }
      // a snapshot for the writer, and progress
      const bool snapshot = checkpoint && Seconds(snap) >= o.checkpoint_every_s / 2;
      std::string blob = snapshot ? run.Encode() : std::string();
      std::lock_guard<std::mutex> lock(mu);
      if (snapshot) {
        blobs[static_cast<std::size_t>(j)] = std::move(blob);
        dirty = true;
        snap = std::chrono::steady_clock::now();
      }
      total_s += run.sim_seconds() - before;
      const double wall = Seconds(t0);
      if (o.progress && wall - last_progress >= 0.5) {
        last_progress = wall;
        o.progress(std::min(1.0, total_s / target_s));
      }
    }
    if (checkpoint) {
      std::string blob = run.Encode();
      std::lock_guard<std::mutex> lock(mu);
      blobs[static_cast<std::size_t>(j)] = std::move(blob);
      dirty = true;
    }
  });
  if (checkpoint) {
    std::unique_lock<std::mutex> lock(mu);
    stop = true;
    cv.notify_all();
    lock.unlock();
    writer.join();
    lock.lock();
    write(lock);
  }
  for (const auto& s : status) KA_RETURN_IF_ERROR(s);
  KA_RETURN_IF_ERROR(write_status);
  if (o.progress) o.progress(1.0);
  for (const auto& r : res.runs) {
    res.complete = res.complete && r->done();
    res.sim_seconds += r->sim_seconds();
  }

  // the greedy evaluation of every final policy, on the baselines' episodes
  std::vector<MeanCi> greedy(static_cast<std::size_t>(jobs));
  if (res.complete && c.learn.eval_episodes > 0) {
    ParallelFor(jobs, o.threads, [&](int j) {
      LearnRun& run = *res.runs[static_cast<std::size_t>(j)];
      auto r = EvaluateLearners(c, run.learners(), run.tracker(), o.taker_tracker, c.learn.eval_episodes, o.seed);
      if (r.ok()) greedy[static_cast<std::size_t>(j)] = *r;
      else status[static_cast<std::size_t>(j)] = r.status();
    });
    for (const auto& s : status) KA_RETURN_IF_ERROR(s);
  }

  // the curves: per tracker, the seeds' moving averages on one grid
  const int points = c.learn.curve_points, window = c.learn.window_episodes;
  std::vector<double> grid;
  for (int p = 1; p <= points; ++p) grid.push_back(o.hours * p / points);
  for (std::size_t ti = 0; ti < o.trackers.size(); ++ti) {
    const std::string& t = o.trackers[ti];
    TrackerCurve tc;
    tc.tracker = t;
    tc.curve.hours = grid;
    std::vector<std::vector<double>> per_seed;
    std::vector<double> last, first, finals, greedy_means;
    for (int s = 0; s < o.seeds; ++s) {
      const std::size_t run_index = ti * static_cast<std::size_t>(o.seeds) + static_cast<std::size_t>(s);
      const LearnRun& run = *res.runs[run_index];
      const auto& h = run.history();
      per_seed.push_back(MovingAverage(h, grid, window));
      const std::size_t w = std::min(h.size(), static_cast<std::size_t>(window));
      for (std::size_t i = h.size() - w; i < h.size(); ++i) last.push_back(h[i].duration_s);
      for (std::size_t i = 0; i < w; ++i) first.push_back(h[i].duration_s);
      if (!per_seed.back().empty() && std::isfinite(per_seed.back().back())) finals.push_back(per_seed.back().back());
      greedy_means.push_back(greedy[run_index].mean);
    }
    // mean and band over the seeds that have reached each point
    for (std::size_t p = 0; p < grid.size(); ++p) {
      double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
      int n = 0;
      for (const auto& v : per_seed)
        if (std::isfinite(v[p])) sum += v[p], lo = std::min(lo, v[p]), hi = std::max(hi, v[p]), ++n;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      tc.curve.mean_s.push_back(n ? sum / n : nan);
      tc.curve.low_s.push_back(n ? lo : nan);
      tc.curve.high_s.push_back(n ? hi : nan);
    }
    tc.final_level = Summarize(last);
    tc.start_level = Summarize(first);
    tc.final_seeds = SpreadOf(finals);
    tc.final_per_seed = finals;
    if (res.complete && c.learn.eval_episodes > 0) tc.greedy = Summarize(greedy_means);
    res.curves.push_back(std::move(tc));
  }

  // the reference levels: given, or the baselines' episodes of the same seed
  if (baselines) {
    res.baselines = *baselines;
    res.has_baselines = true;
  } else if (o.baseline_episodes > 0 && res.complete) {
    BaselinesOptions bo;
    bo.episodes = o.baseline_episodes;
    bo.seed = o.seed;
    bo.threads = o.threads;
    bo.trackers = o.trackers;
    bo.taker_tracker = o.taker_tracker;
    auto b = RunBaselines(c, bo);
    if (!b.ok()) return b.status();
    res.baselines = std::move(b).value();
    res.has_baselines = true;
  }
  res.wall_seconds = Seconds(t0);
  return res;
}

}  // namespace ka::exp
