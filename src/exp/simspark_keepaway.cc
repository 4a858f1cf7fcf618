#include "exp/simspark_keepaway.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include "core/io.h"
#include "exp/keepaway_episode.h"
#include "exp/keepaway_trainer.h"
#include "exp/simspark_session.h"
#include "exp/track_output.h"
#include "keepaway/decisions.h"
#include "keepaway/policy.h"
#include "keepaway/state.h"
#include "live/session.h"
#include "rl/serialize.h"
#include "simspark/effectors.h"
#include "track/factory.h"

namespace ka::exp {

namespace {

using live::AgentLink;
using live::LiveSession;
using live::WallNow;
using simspark::Side;

constexpr int kProgressVersion = 1;

// Counts the keepers' decisions of an episode; `on_pass` (may be empty) hears of each pass decision.
class DecisionCounter final : public keepaway::EpisodeObserver {
 public:
  void OnDecision(const keepaway::DecisionRecord& d) override {
    ++decisions;
    (d.action == 0 ? holds : passes) += 1;
    if (d.action != 0 && on_pass) on_pass(d.keeper);
  }
  long long decisions = 0, holds = 0, passes = 0;
  std::function<void(int keeper)> on_pass;
};

nlohmann::json PassRecordJson(const PassRecord& p) {
  return {{"passer", p.passer},         {"intended", p.intended},     {"skill_s", p.skill_s}, {"speed_mps", p.speed_mps},
          {"distance_m", p.distance_m}, {"outcome", p.outcome},       {"to_intended", p.to_intended}};
}

PassRecord PassRecordFromJson(const nlohmann::json& j) {
  PassRecord p;
  p.passer = j.at("passer").get<int>();
  p.intended = j.at("intended").get<int>();
  p.skill_s = j.at("skill_s").get<double>();
  p.speed_mps = j.at("speed_mps").get<double>();
  p.distance_m = j.at("distance_m").get<double>();
  p.outcome = j.at("outcome").get<std::string>();
  p.to_intended = j.at("to_intended").get<bool>();
  return p;
}

std::string CellKey(const std::string& b, const std::string& t, int ep) { return b + "/" + t + "/" + std::to_string(ep); }

nlohmann::json ProgressHeader(const SimsparkKeepawayOptions& o, const std::vector<std::string>& policy_files) {
  return {{"progress", "simspark keepaway"}, {"version", kProgressVersion}, {"seed", o.seed},
          {"behaviors", o.behaviors},        {"trackers", o.trackers},      {"taker_tracker", o.taker_tracker},
          {"robot_type", o.robot_type},      {"policies", policy_files}};
}

// The finished episodes of an earlier run on the same progress file; an
// unreadable last line (a run killed while writing it) is dropped.
Result<std::vector<LiveEpisode>> ReadProgress(const std::string& path, const nlohmann::json& header) {
  std::vector<LiveEpisode> done;
  if (path.empty() || !std::filesystem::exists(path)) return done;
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < text->size()) {
    const std::size_t nl = text->find('\n', at);
    if (nl == std::string::npos) break;  // no newline: cut off mid-write
    lines.push_back(text->substr(at, nl - at));
    at = nl + 1;
  }
  if (lines.empty()) return done;
  const nlohmann::json h = nlohmann::json::parse(lines[0], nullptr, false);
  if (h.is_discarded() || h.value("progress", "") != "simspark keepaway")
    return Status::Error(path + ": not a simspark keepaway progress file");
  for (const char* key : {"seed", "behaviors", "trackers", "taker_tracker", "robot_type", "policies"})
    if (h.value(key, nlohmann::json()) != header[key])
      return Status::Error(path + ": written by a run with another " + std::string(key) + " (" + h.value(key, nlohmann::json()).dump() +
                           ", now " + header[key].dump() + "); use another --out or the same options");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, false);
    if (j.is_discarded()) {
      if (i + 1 == lines.size()) break;
      return Status::Error(path + ": line " + std::to_string(i + 1) + " is not JSON");
    }
    auto e = LiveEpisodeFromJson(j);
    if (!e.ok()) return Status::Error(path + ": line " + std::to_string(i + 1) + ": " + e.status().message());
    done.push_back(std::move(e).value());
  }
  return done;
}

// Appends one line and flushes it.
Status AppendLine(const std::string& path, const std::string& line) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) KA_RETURN_IF_ERROR(EnsureDirectory(parent.string()));
  std::ofstream f(path, std::ios::app | std::ios::binary);
  if (!f) return Status::Error("cannot write " + path);
  f << line << '\n';
  f.flush();
  return f ? Status::Ok() : Status::Error("cannot write " + path);
}

int TrackerIndex(const live::NaoAgent& a, const std::string& name) {
  const auto& n = a.tracker_names();
  const auto it = std::find(n.begin(), n.end(), name);
  return it == n.end() ? -1 : static_cast<int>(it - n.begin());
}

void Add(FoulCounts& into, const FoulCounts& from) {
  for (const auto& [k, v] : from) into[k] += v;
}

}  // namespace

std::string FoulKey(const simspark::MonitorFoul& f) {
  const char* who = f.side == Side::kLeft ? "keeper_" : f.side == Side::kRight ? "taker_" : "";
  return who + simspark::FoulTypeName(f.type);
}

nlohmann::json LiveEpisodeJson(const LiveEpisode& e) {
  const KeepawayEpisodeOutcome& o = e.outcome;
  nlohmann::json passes = nlohmann::json::array();
  for (const PassRecord& p : o.passes) passes.push_back(PassRecordJson(p));
  return {{"behavior", e.behavior},
          {"tracker", e.tracker},
          {"episode", o.episode},
          {"start_s", o.start_s},
          {"end_s", o.end_s},
          {"duration_s", o.duration_s},
          {"ended", keepaway::EndReasonName(o.reason)},
          {"cycles", o.cycles},
          {"decisions", o.decisions},
          {"hold_decisions", o.hold_decisions},
          {"pass_decisions", o.pass_decisions},
          {"kicks", o.kicks},
          {"kick_misses", o.kick_misses},
          {"falls", o.falls},
          {"keeper_ball_error_m", o.keeper_ball_error_m},
          {"keeper_ball_unseen", o.keeper_ball_unseen},
          {"heard_ball_cycles", o.heard_ball_cycles},
          {"passes", passes},
          {"contact", ContactJson(o.contact)},
          {"fouls", e.fouls},
          {"play_on_restores", e.play_on_restores},
          {"session_game_s", e.session_game_s},
          {"session_wall_s", e.session_wall_s}};
}

Result<LiveEpisode> LiveEpisodeFromJson(const nlohmann::json& j) {
  LiveEpisode e;
  try {
    e.behavior = j.at("behavior").get<std::string>();
    e.tracker = j.at("tracker").get<std::string>();
    KeepawayEpisodeOutcome& o = e.outcome;
    o.episode = j.at("episode").get<int>();
    o.start_s = j.at("start_s").get<double>();
    o.end_s = j.at("end_s").get<double>();
    o.duration_s = j.at("duration_s").get<double>();
    const std::string ended = j.at("ended").get<std::string>();
    o.reason = ended == "out" ? keepaway::EndReason::kOut
               : ended == "taken" ? keepaway::EndReason::kTaken
               : ended == "time" ? keepaway::EndReason::kTimeLimit
                                 : keepaway::EndReason::kNone;
    if (o.reason == keepaway::EndReason::kNone) return Status::Error("unknown end '" + ended + "'");
    o.cycles = j.at("cycles").get<long long>();
    o.decisions = j.at("decisions").get<long long>();
    o.hold_decisions = j.at("hold_decisions").get<long long>();
    o.pass_decisions = j.at("pass_decisions").get<long long>();
    o.kicks = j.at("kicks").get<long long>();
    o.falls = j.at("falls").get<long long>();
    o.keeper_ball_error_m = j.at("keeper_ball_error_m").get<double>();
    o.keeper_ball_unseen = j.at("keeper_ball_unseen").get<double>();
    o.heard_ball_cycles = j.at("heard_ball_cycles").get<long long>();
    e.fouls = j.at("fouls").get<FoulCounts>();
    e.play_on_restores = j.at("play_on_restores").get<long long>();
    // absent in files of runs before they were written
    e.session_game_s = j.value("session_game_s", 0.0);
    e.session_wall_s = j.value("session_wall_s", 0.0);
    // absent in files of runs before the passes were judged live
    o.kick_misses = j.value("kick_misses", 0LL);
    if (j.contains("passes"))
      for (const auto& p : j.at("passes")) o.passes.push_back(PassRecordFromJson(p));
    // absent in files of runs before contacts were measured
    if (j.contains("contact")) o.contact = ContactFromJson(j.at("contact"));
  } catch (const nlohmann::json::exception& x) {
    return Status::Error(std::string("a malformed episode: ") + x.what());
  }
  return e;
}

std::optional<KeepawayTruth> KeepawayTruthFromScene(const simspark::MonitorScene& scene, int keepers, int takers) {
  const auto ball = scene.Ball();
  if (!ball) return std::nullopt;
  KeepawayTruth t;
  t.time_s = scene.time_s();
  t.ball = {ball->x, ball->y};
  const std::vector<simspark::RobotTruth> robots = scene.Robots();
  auto find = [&](Side side, int unum) -> const simspark::RobotTruth* {
    for (const auto& r : robots)
      if (r.side == side && r.unum == unum) return &r;
    return nullptr;
  };
  for (int k = 1; k <= keepers; ++k) {
    const simspark::RobotTruth* r = find(Side::kLeft, k);
    if (!r) return std::nullopt;
    t.keepers.push_back(r->pose.p);
    t.lying.push_back(r->torso_m.z < live::kFallenTorsoHeightM);
  }
  for (int j = 1; j <= takers; ++j) {
    const simspark::RobotTruth* r = find(Side::kRight, j);
    if (!r) return std::nullopt;
    t.takers.push_back(r->pose.p);
    t.lying.push_back(r->torso_m.z < live::kFallenTorsoHeightM);
  }
  return t;
}

void MonitorReferee::Reset(const simspark::MonitorScene& scene) {
  referee_.Reset(scene.time_s());
  passes_.Reset(scene.time_s());
  contact_.Reset();
  last_time_s_ = scene.time_s();
  fouls_seen_ = scene.fouls().size();
  fouls_.clear();
  judged_ = 0;
}

keepaway::EndReason MonitorReferee::Update(const simspark::MonitorScene& scene) {
  // the fouls called since the reset
  for (; fouls_seen_ < scene.fouls().size(); ++fouls_seen_) {
    const simspark::MonitorFoul& f = scene.fouls()[fouls_seen_];
    if (!f.repeat) ++fouls_[FoulKey(f)];
  }
  if (referee_.ended() || !(scene.time_s() > last_time_s_)) return referee_.reason();
  const auto truth = KeepawayTruthFromScene(scene, p_.keepers, p_.takers);
  if (!truth) return referee_.reason();  // a robot or the ball not in the scene: not judged
  last_time_s_ = truth->time_s;
  ++judged_;
  const keepaway::RefereeInput in{truth->time_s, truth->ball, truth->keepers, truth->takers};
  // the passes first, as embedded: a pass that ends the episode is judged on its last frame
  passes_.Update(in);
  std::vector<Vec2> robots = truth->keepers;
  robots.insert(robots.end(), truth->takers.begin(), truth->takers.end());
  contact_.Update(truth->time_s, robots, truth->lying);
  return referee_.Update(in);
}

Result<std::vector<std::string>> KeepawayPlacementCommands(const keepaway::EpisodeStart& start, double torso_z_m,
                                                           double ball_radius_m) {
  std::vector<std::string> out;
  auto move = [&](Side side, int unum, const Pose2& p) -> Status {
    auto m = simspark::TrainerAgentHeading(side, unum, {p.p.x, p.p.y, torso_z_m}, p.theta);
    if (!m.ok()) return m.status();
    out.push_back(std::move(m).value());
    return Status::Ok();
  };
  for (std::size_t k = 0; k < start.keepers.size(); ++k)
    KA_RETURN_IF_ERROR(move(Side::kLeft, static_cast<int>(k) + 1, start.keepers[k]));
  for (std::size_t j = 0; j < start.takers.size(); ++j)
    KA_RETURN_IF_ERROR(move(Side::kRight, static_cast<int>(j) + 1, start.takers[j]));
  out.push_back(simspark::TrainerBall({start.ball.x, start.ball.y, ball_radius_m}, {0, 0, 0}));
  out.push_back(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn));
  return out;
}

Result<KeeperPolicySource> LoadKeeperPolicies(const std::vector<std::string>& files, int keepers, int takers) {
  KeeperPolicySource src;
  src.files = files;
  if (files.empty()) return src;
  if (files.size() != 1 && static_cast<int>(files.size()) != keepers)
    return Status::Error("--policy needs one file for all keepers or one for each of the " + std::to_string(keepers));
  const int vars = keepaway::NumStateVars(keepers, takers), actions = keepaway::NumActions(keepers);
  for (int k = 0; k < keepers; ++k) {
    const std::string& f = files[files.size() == 1 ? 0 : static_cast<std::size_t>(k)];
    auto p = rl::LoadPolicy(f);
    if (!p.ok()) return p.status();
    if ((*p)->num_vars() != vars || (*p)->num_actions() != actions)
      return Status::Error(f + ": a policy for " + std::to_string((*p)->num_vars()) + " state variables and " +
                           std::to_string((*p)->num_actions()) + " actions; keepaway " + std::to_string(keepers) + " vs " +
                           std::to_string(takers) + " has " + std::to_string(vars) + " and " + std::to_string(actions));
    // greedy: learning and exploration off
    (*p)->SetLearning(false);
    (*p)->SetEpsilon(0.0);
    src.learned.push_back(std::move(p).value());
  }
  return src;
}

Result<std::vector<std::unique_ptr<keepaway::KeeperPolicy>>> KeeperPolicySource::Make(const std::string& behavior,
                                                                                      int keepers, int takers) const {
  std::vector<std::unique_ptr<keepaway::KeeperPolicy>> out;
  if (behavior == "learned") {
    if (learned.empty()) return Status::Error("the behaviour 'learned' needs --policy FILE");
    for (int k = 0; k < keepers; ++k) out.push_back(std::make_unique<keepaway::LearnerPolicy>(*learned[static_cast<std::size_t>(k)]));
    return out;
  }
  for (int k = 0; k < keepers; ++k) {
    auto p = keepaway::MakeBaselinePolicy(behavior, keepers, takers);
    if (!p.ok()) return Status::Error(p.status().message() + " (or learned, with --policy)");
    out.push_back(std::move(p).value());
  }
  return out;
}

Result<SimsparkKeepawayResult> RunSimsparkKeepaway(const Config& config, const SimsparkKeepawayOptions& opt,
                                                   const KeeperPolicySource& policies,
                                                   const std::function<void(const LiveEpisode&, int, int)>& progress) {
  // refuse bad input before connecting
  const keepaway::KeepawayParams& kp = config.keepaway;
  const int nk = kp.keepers, nt = kp.takers, n = nk + nt;
  if (opt.episodes < 1) return Status::Error("--episodes must be at least 1 (got " + std::to_string(opt.episodes) + ")");
  if (opt.server.monitor_port == 0) return Status::Error("simspark keepaway needs the monitor port for the trainer and the referee");
  if (n > 11) return Status::Error("simspark keepaway drives at most 11 robots a team");
  KA_RETURN_IF_ERROR(config.Validate());
  if (opt.behaviors.empty() || opt.trackers.empty()) return Status::Error("--behaviors and --trackers must name at least one");
  for (const auto& b : opt.behaviors) KA_RETURN_IF_ERROR(policies.Make(b, nk, nt).status());
  for (const auto& t : opt.trackers) KA_RETURN_IF_ERROR(track::MakeTracker(t, config.track).status());
  KA_RETURN_IF_ERROR(track::MakeTracker(opt.taker_tracker, config.track).status());

  // what an earlier run on the same progress file finished
  const nlohmann::json header = ProgressHeader(opt, policies.files);
  auto earlier = ReadProgress(opt.progress_path, header);
  if (!earlier.ok()) return earlier.status();
  SimsparkKeepawayResult res;
  std::set<std::string> done;
  for (auto& e : *earlier) {
    if (e.outcome.episode >= opt.episodes || !done.insert(CellKey(e.behavior, e.tracker, e.outcome.episode)).second) continue;
    res.episodes.push_back(std::move(e));
  }
  res.resumed = static_cast<int>(res.episodes.size());
  struct Job {
    std::string behavior, tracker;
    int episode;
  };
  std::vector<Job> jobs;
  for (int ep = 0; ep < opt.episodes; ++ep)
    for (const auto& b : opt.behaviors)
      for (const auto& t : opt.trackers)
        if (!done.count(CellKey(b, t, ep))) jobs.push_back({b, t, ep});
  const int total = opt.episodes * static_cast<int>(opt.behaviors.size() * opt.trackers.size());

  const double wall0 = WallNow();
  if (!jobs.empty()) {
    KA_RETURN_IF_ERROR(live::PrepareRecordDir(opt.server));
    auto model = motion::NaoModel::ForType(opt.robot_type);
    if (!model.ok()) return model.status();
    const double torso_z = model->torso_height_m + 0.02;  // m, dropped from 2 cm, as the soccer runs; ours
    LiveSession s(opt.server);
    KA_RETURN_IF_ERROR(s.OpenMonitor());
    // a server that has played already ignores beams: back to before the kick-off first
    KA_RETURN_IF_ERROR(s.SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kBeforeKickOff)));

    // the robots, one at a time: keepers on the left, takers on the right (beams in the own team's frame)
    auto add = [&](int i) -> Status {
      const bool keeper = i < nk;
      const int index = keeper ? i : i - nk;
      const Vec3 beam{-1.0 - index, keeper ? -5.0 : 5.0, 0};
      const Pose2 start = keeper ? Pose2{{beam.x, beam.y}, 0} : Pose2{{-beam.x, -beam.y}, kPi};
      auto agent = MakeNaoAgent(config, keeper ? live::Behavior::kKeeper : live::Behavior::kTaker, opt.robot_type, start,
                                keeper ? opt.trackers[0] : opt.taker_tracker, index);
      if (!agent.ok()) return agent.status();
      (*agent)->set_paused(true);
      Status st = s.AddAgent(index + 1, beam, opt.robot_type, std::move(agent).value(), keeper ? "" : opt.taker_team,
                             keeper ? Side::kLeft : Side::kRight);
      if (!st.ok() && i > 0)
        return Status::Error("only " + std::to_string(i) + " of " + std::to_string(n) + " agents connected: " + st.message());
      return st;
    };
    KA_RETURN_IF_ERROR(add(0));
    AgentLink& first = *s.agents()[0];
    auto agent_of = [&](int i) -> live::NaoAgent& { return *s.agents()[static_cast<std::size_t>(i)]->agent; };

    // one episode's state
    std::vector<keepaway::EpisodeStart> starts;
    for (const Job& j : jobs) starts.push_back(KeepawayStart(config, opt.seed, j.episode));
    Job job;
    std::vector<std::unique_ptr<keepaway::KeeperPolicy>> owned;
    std::vector<keepaway::KeeperPolicy*> raw;
    std::unique_ptr<keepaway::KeeperDecisions> decisions;
    DecisionCounter counter;
    bool kicked_off = false;
    double last_end_game = -1, last_end_wall = wall0;
    long long kicks0 = 0, falls0 = 0, err_n = 0, unseen_n = 0, heard_n = 0;
    double err_sum = 0;
    auto game_time_of = [&](int i) {
      const auto& gs = agent_of(i).last().game_state;
      return gs ? gs->game_time_s : 0.0;
    };
    std::vector<long long> kicks_seen(static_cast<std::size_t>(nk), 0);
    auto agents_now = [&](bool latest) {
      double t = latest ? -1e18 : 1e18;
      for (int i = 0; i < nk; ++i) {
        const double v = agent_of(i).world().time_s();
        t = latest ? std::max(t, v) : std::min(t, v);
      }
      return t;
    };
    auto totals = [&](long long* kicks, long long* falls) {
      *kicks = *falls = 0;
      for (int i = 0; i < n; ++i) {
        if (i < nk) *kicks += agent_of(i).motion().kicks();
        *falls += s.agents()[static_cast<std::size_t>(i)]->report.monitor_falls;
      }
    };
    Status failed = Status::Ok();

    // what the trainer does to this session
    class Host final : public KeepawayTrainerHost {
     public:
      std::function<Status(const std::string&)> send;
      std::function<void(bool)> pause;
      std::function<Status(int, const keepaway::EpisodeStart&)> placed;
      std::function<void()> started;
      std::function<void(const simspark::MonitorScene&)> judged;
      std::function<Status(int, const MonitorReferee&, long long)> ended;
      Status SendMonitor(const std::string& m) override { return send(m); }
      void PauseAgents(bool p) override { pause(p); }
      Status EpisodePlaced(int i, const keepaway::EpisodeStart& st) override { return placed(i, st); }
      void PlayStarted() override { started(); }
      void Judged(const simspark::MonitorScene& sc) override { judged(sc); }
      Status EpisodeEnded(int i, const MonitorReferee& r, long long restores) override { return ended(i, r, restores); }
    } host;
    KeepawayTrainerParams tp;
    tp.stall_s = opt.server.timeout_s;
    tp.torso_z_m = torso_z;
    tp.ball_radius_m = config.sim.ball.radius_m;
    KeepawayTrainer trainer(tp, kp, starts, &host);

    host.send = [&](const std::string& m) { return s.SendMonitor(m); };
    host.pause = [&](bool p) {
      for (int i = 0; i < n; ++i) agent_of(i).set_paused(p);
    };

    // the episode placed: the keepers' policies and decisions, seeded as the embedded episode's
    host.placed = [&](int index, const keepaway::EpisodeStart& start) -> Status {
      job = jobs[static_cast<std::size_t>(index)];
      auto made = policies.Make(job.behavior, nk, nt);
      if (!made.ok()) return made.status();
      owned = std::move(made).value();
      raw.clear();
      for (auto& p : owned) raw.push_back(p.get());
      counter = DecisionCounter{};
      // a pass decision starts the keeper's skill time, on the game clock the monitor's frames carry
      counter.on_pass = [&](int k) { trainer.referee().passes().PassDecided(k, game_time_of(k)); };
      decisions = std::make_unique<keepaway::KeeperDecisions>(raw, KeepawayPolicyStream(opt.seed, job.episode), &counter);
      decisions->StartEpisode(agents_now(false));
      // every agent starts afresh where it is put (field frame), on the cell's tracker
      for (int i = 0; i < n; ++i) {
        live::NaoAgent& a = agent_of(i);
        a.StartRun(i < nk ? start.keepers[static_cast<std::size_t>(i)] : start.takers[static_cast<std::size_t>(i - nk)]);
        a.set_control_tracker(TrackerIndex(a, i < nk ? job.tracker : opt.taker_tracker));
        if (i < nk) a.set_decisions(decisions.get());
      }
      return Status::Ok();
    };

    // the referee starts: the episode's counters
    host.started = [&] {
      for (int k = 0; k < nk; ++k) kicks_seen[static_cast<std::size_t>(k)] = agent_of(k).motion().kicks();
      totals(&kicks0, &falls0);
      err_n = unseen_n = heard_n = 0;
      err_sum = 0;
    };

    // how well the keepers know the ball, and who acts on a heard one (evaluation only)
    host.judged = [&](const simspark::MonitorScene& scene) {
      const Vec2 ball = XY(*scene.Ball());
      for (int i = 0; i < n; ++i) {
        const agent::WorldModel& wm = agent_of(i).world();
        if (wm.ball_known() && wm.ball_from_hearing()) ++heard_n;
        if (i >= nk || !wm.ball_known()) continue;
        err_sum += Distance(wm.ball(), ball);
        ++err_n;
        unseen_n += wm.time_since_ball_seen() > env::kBallUnseenS;
      }
    };

    host.ended = [&](int, const MonitorReferee& referee, long long restores) -> Status {
      const keepaway::Referee& r = referee.referee();
      LiveEpisode e;
      e.behavior = job.behavior;
      e.tracker = job.tracker;
      KeepawayEpisodeOutcome& o = e.outcome;
      o.episode = job.episode;
      o.start_s = r.start_s();
      o.end_s = r.end_s();
      o.duration_s = r.duration_s();
      o.reason = r.reason();
      o.cycles = std::llround(o.duration_s / config.walk.cycle_s);
      o.decisions = counter.decisions;
      o.hold_decisions = counter.holds;
      o.pass_decisions = counter.passes;
      long long kicks = 0, falls = 0;
      totals(&kicks, &falls);
      o.kicks = kicks - kicks0;
      o.falls = falls - falls0;
      o.keeper_ball_error_m = err_n > 0 ? err_sum / static_cast<double>(err_n) : 0.0;
      o.keeper_ball_unseen = err_n > 0 ? static_cast<double>(unseen_n) / static_cast<double>(err_n) : 0.0;
      o.heard_ball_cycles = heard_n;
      // the passes on the monitor's truth
      o.passes = referee.passes().passes();
      o.kick_misses = referee.passes().kick_misses();
      o.contact = referee.contact().counts();
      e.fouls = referee.fouls();
      e.play_on_restores = restores;
      const double game_now = first.agent->last().now_s.value_or(0);
      e.session_game_s = game_now - (last_end_game < 0 ? first.first_now : last_end_game);
      e.session_wall_s = WallNow() - last_end_wall;
      last_end_game = game_now;
      last_end_wall = WallNow();
      decisions->EndEpisode(agents_now(true), o.reason);
      for (int i = 0; i < nk; ++i) agent_of(i).set_decisions(nullptr);
      if (!opt.progress_path.empty()) {
        // the header with the first episode: a run that finished none leaves nothing behind
        if (!std::filesystem::exists(opt.progress_path)) KA_RETURN_IF_ERROR(AppendLine(opt.progress_path, header.dump()));
        KA_RETURN_IF_ERROR(AppendLine(opt.progress_path, LiveEpisodeJson(e).dump()));
      }
      Add(res.fouls, e.fouls);
      res.episodes.push_back(std::move(e));
      if (progress) progress(res.episodes.back(), static_cast<int>(res.episodes.size()), total);
      return Status::Ok();
    };

    s.set_done([&] { return trainer.done() || !failed.ok(); });
    s.set_on_clock([&]() -> Status {
      if (!kicked_off || trainer.done()) return Status::Ok();
      // the keepers' kick motions that started, each with the keeper it aims at
      if (trainer.stage() == TrainerStage::kPlay)
        for (int k = 0; k < nk; ++k) {
          const long long kicks = agent_of(k).motion().kicks();
          if (kicks == kicks_seen[static_cast<std::size_t>(k)]) continue;
          kicks_seen[static_cast<std::size_t>(k)] = kicks;
          const keepaway::KeeperAgent* keeper = agent_of(k).keeper();
          trainer.referee().passes().KickStarted(k, keeper ? keeper->pass_receiver().value_or(-1) : -1, game_time_of(k));
        }
      TrainerClocks c;
      c.agent_s = first.agent->last().now_s.value_or(0);
      c.game_s = game_time_of(0);
      if (const auto& gs = first.agent->last().game_state) c.play_mode = gs->play_mode;
      for (int i = 0; i < n; ++i) c.busy = c.busy || agent_of(i).motion().busy();
      c.wall_s = WallNow();
      return trainer.Step(c, s.scene());
    });

    // connect every robot, then kick off once the last one stands; then the episodes
    const double connect_limit_s = 30.0 + 10.0 * n;  // s of wall time to make every robot; ours
    while (!trainer.done()) {
      KA_RETURN_IF_ERROR(s.Pump());
      const int have = static_cast<int>(s.agents().size());
      if (have < n && s.LastAgentSettled(live::kSettleCyclesPerAgent)) {
        KA_RETURN_IF_ERROR(add(have));
      } else if (!kicked_off && have == n && s.LastAgentSettled(live::kSettleCyclesPerAgent)) {
        KA_RETURN_IF_ERROR(s.StartGameClock());
        kicked_off = true;
      }
      if (!kicked_off && WallNow() - wall0 > connect_limit_s)
        return Status::Error("only " + std::to_string(have) + " of " + std::to_string(n) +
                             " robots were made and beamed in " + FormatDouble(connect_limit_s) + " s");
    }
    s.FinishReports();
    for (int i = 0; i < n; ++i) {
      res.says_dropped += agent_of(i).counts().says_dropped;
      res.parse_errors += agent_of(i).counts().parse_errors;
    }
    res.game_seconds = first.first_now >= 0 ? first.agent->last().now_s.value_or(0) - first.first_now : 0;
    // the fouls outside episodes: all the server called, less those during them
    FoulCounts all;
    for (const auto& f : s.scene().fouls())
      if (!f.repeat) ++all[FoulKey(f)];
    for (const auto& [k, v] : all) {
      const long long during = res.fouls.count(k) ? res.fouls.at(k) : 0;
      if (v > during) res.fouls_between[k] = v - during;
    }
  }
  res.session_wall_seconds = WallNow() - wall0;
  for (const auto& e : res.episodes) {
    res.run_game_seconds += e.session_game_s;
    res.run_wall_seconds += e.session_wall_s;
  }
  // the fouls of the resumed episodes too
  for (int i = 0; i < res.resumed; ++i) Add(res.fouls, res.episodes[static_cast<std::size_t>(i)].fouls);

  // the cells in `baselines` form
  BaselinesResult& tb = res.table;
  tb.options.episodes = opt.episodes;
  tb.options.seed = opt.seed;
  tb.options.behaviors = opt.behaviors;
  tb.options.trackers = opt.trackers;
  tb.options.taker_tracker = opt.taker_tracker;
  tb.keepers = nk;
  tb.takers = nt;
  for (const auto& b : opt.behaviors)
    for (const auto& t : opt.trackers) {
      CellResult cell;
      cell.behavior = b;
      cell.tracker = t;
      for (const auto& e : res.episodes)
        if (e.behavior == b && e.tracker == t) cell.episodes.push_back(e.outcome);
      std::sort(cell.episodes.begin(), cell.episodes.end(),
                [](const KeepawayEpisodeOutcome& x, const KeepawayEpisodeOutcome& y) { return x.episode < y.episode; });
      SummarizeCell(cell);
      for (const auto& e : cell.episodes) tb.sim_seconds += e.duration_s;
      tb.cells.push_back(std::move(cell));
    }
  // the wall time of the whole run where the episodes recorded it, else this session's
  tb.wall_seconds = res.run_wall_seconds > 0 ? res.run_wall_seconds : res.game_seconds > 0 ? res.session_wall_seconds : 0.0;
  return res;
}

namespace {

nlohmann::json FoulJson(const FoulCounts& f) {
  nlohmann::json j = nlohmann::json::object();
  long long total = 0;
  for (const auto& [k, v] : f) {
    j[k] = v;
    total += v;
  }
  j["total"] = total;
  return j;
}

}  // namespace

Status WriteSimsparkKeepawayOutputs(const SimsparkKeepawayResult& r, const SimsparkKeepawayOptions& opt,
                                    const BaselinesResult* embedded, const std::vector<std::string>& overrides,
                                    const std::string& dir) {
  KA_RETURN_IF_ERROR(WriteBaselinesOutputs(r.table, overrides, dir));
  // the live additions over the `baselines` summary
  nlohmann::json j = BaselinesSummaryJson(r.table, overrides);
  j["command"] = "simspark keepaway";
  j.erase("threads");
  j.erase("speed_x_realtime_per_thread");
  j["server"] = {{"host", opt.server.host},
                 {"agent_port", opt.server.agent_port},
                 {"monitor_port", opt.server.monitor_port},
                 {"sync", opt.server.sync},
                 {"agents", r.table.keepers + r.table.takers},
                 {"robot_type", opt.robot_type},
                 {"keepaway_mode", false}};
  j["team_keepers"] = opt.server.team;
  j["team_takers"] = opt.taker_team;
  // the world's time: episodes and the trainer's placements between them, this session only
  j["game_seconds"] = r.game_seconds;
  j["session_wall_seconds"] = r.session_wall_seconds;
  j["speed_x_realtime"] = OrNull(r.session_wall_seconds > 0 && r.game_seconds > 0, r.game_seconds / r.session_wall_seconds);
  // over every episode that recorded its cost (resumed sessions too)
  j["run_game_seconds"] = r.run_game_seconds;
  j["run_wall_seconds"] = r.run_wall_seconds;
  j["run_speed_x_realtime"] = OrNull(r.run_wall_seconds > 0, r.run_game_seconds / r.run_wall_seconds);
  j["resumed_episodes"] = r.resumed;
  j["says_dropped"] = r.says_dropped;
  j["parse_errors"] = r.parse_errors;
  nlohmann::json fouls = FoulJson(r.fouls);
  fouls["between_episodes"] = FoulJson(r.fouls_between);
  for (const auto& c : r.table.cells) {
    FoulCounts f;
    long long restores = 0;
    for (const auto& e : r.episodes)
      if (e.behavior == c.behavior && e.tracker == c.tracker) {
        Add(f, e.fouls);
        restores += e.play_on_restores;
      }
    fouls["cells"][c.behavior][c.tracker] = FoulJson(f);
    j["table2"][c.behavior][c.tracker]["fouls"] = FoulJson(f);
    j["table2"][c.behavior][c.tracker]["play_on_restores"] = restores;
  }
  j["fouls"] = fouls;
  if (embedded) {
    const nlohmann::json e = BaselinesSummaryJson(*embedded, overrides);
    j["embedded"] = {{"table2", e["table2"]}, {"episodes", e["episodes"]}, {"seed", e["seed"]}, {"outputs", "embedded/"}};
  }
  const std::filesystem::path d(dir);
  KA_RETURN_IF_ERROR(WriteFileAtomic((d / "summary.json").string(), j.dump(2) + "\n"));
  return WriteFileAtomic((d / "table2.txt").string(), FormatSimsparkKeepawayTable(r, embedded));
}

std::string FormatSimsparkKeepawayTable(const SimsparkKeepawayResult& r, const BaselinesResult* embedded) {
  // the table without its speed line: the server's pace follows, in game seconds
  std::string table = FormatBaselinesTable(r.table);
  if (const auto at = table.find("\nspeed: "); at != std::string::npos) table.erase(at + 1);
  std::string out = "On rcssserver3d (judged from the monitor):\n" + table;
  char buf[256];
  std::snprintf(buf, sizeof buf, "\nserver: %.0f game seconds in %.1f s wall = %.2fx real time (%d episodes resumed)\n",
                r.game_seconds, r.session_wall_seconds, r.session_wall_seconds > 0 ? r.game_seconds / r.session_wall_seconds : 0.0,
                r.resumed);
  out += buf;
  if (r.run_wall_seconds > 0) {
    std::snprintf(buf, sizeof buf, "whole run: %.0f game seconds in %.1f s wall = %.2fx real time\n", r.run_game_seconds,
                  r.run_wall_seconds, r.run_game_seconds / r.run_wall_seconds);
    out += buf;
  }
  out += "fouls during episodes (penalties):";
  if (r.fouls.empty()) out += " none";
  for (const auto& [k, v] : r.fouls) out += " " + k + " " + std::to_string(v);
  out += "\n";
  if (embedded) out += "\nOn the embedded simulator, the same cells and seed:\n" + FormatBaselinesTable(*embedded);
  return out;
}

}  // namespace ka::exp
