#include "exp/simspark_live.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>

#include "core/io.h"
#include "core/rng.h"
#include "exp/track_output.h"
#include "live/body_link.h"
#include "motion/body.h"
#include "simspark/connection.h"
#include "simspark/effectors.h"
#include "simspark/transcript.h"
#include "motion/joint_controller.h"
#include "motion/walk.h"

namespace ka::exp {

namespace {

using simspark::Connection;
using simspark::TranscriptWriter;

double WallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// One agent connection: socket, transcripts, the agent, its start-up stage.
struct AgentLink {
  Connection conn;
  TranscriptWriter recv, sent;
  std::unique_ptr<SimsparkAgent> agent;
  int unum = 1;
  Vec3 beam;             // x, y (own team frame), rot (deg)
  int stage = 0;         // 0: scene sent, 1: init sent, 2: beam sent, 3: running
  double first_now = -1;
  long long replies = 0;
  // the monitor's view of this robot
  bool lying = false;
  double lying_since_s = 0;
  LiveAgentReport report;
};

// Messages a monitor may skip before its (reqfullstate) is sent again.
constexpr int kFullStateRetryMessages = 25;  // one second of the 25 Hz stream; ours

// A live session: agents and an optional monitor, one polling loop.
class LiveSession {
 public:
  LiveSession(const Config& c, const SimsparkServerOptions& s) : config_(c), server_(s) {}

  Status OpenMonitor() {
    if (server_.monitor_port == 0) return Status::Ok();
    auto c = Connection::Open(server_.host, server_.monitor_port, server_.timeout_s, "monitor port");
    if (!c.ok()) return c.status();
    monitor_ = std::move(c).value();
    if (!server_.record_dir.empty()) {
      auto r = TranscriptWriter::Create(server_.record_dir + "/monitor.txt", false);
      if (!r.ok()) return r.status();
      monitor_recv_ = std::move(r).value();
      auto s = TranscriptWriter::Create(server_.record_dir + "/monitor_sent.txt", true);
      if (!s.ok()) return s.status();
      monitor_sent_ = std::move(s).value();
    }
    return Status::Ok();
  }

  // Connects one agent and asks the server for its robot. Call it for the
  // next agent only once the previous one is beamed (running()): robots
  // made in the same cycle appear in the same place and knock each other
  // over.
  Status AddAgent(int unum, Vec3 beam, int robot_type = 0) {
    auto link = std::make_unique<AgentLink>();
    link->unum = unum;
    link->beam = beam;
    link->report.unum = unum;
    auto a = SimsparkAgent::Make(config_);
    if (!a.ok()) return a.status();
    link->agent = std::move(a).value();
    link->agent->set_team(server_.team);
    auto c = Connection::Open(server_.host, server_.agent_port, server_.timeout_s, "agent port");
    if (!c.ok()) return c.status();
    link->conn = std::move(c).value();
    if (!server_.record_dir.empty()) {
      const std::string base = server_.record_dir + "/agent" + std::to_string(agents_.size() + 1);
      auto r = TranscriptWriter::Create(base + ".txt", false);
      if (!r.ok()) return r.status();
      link->recv = std::move(r).value();
      auto s = TranscriptWriter::Create(base + "_sent.txt", true);
      if (!s.ok()) return s.status();
      link->sent = std::move(s).value();
    }
    // create the robot
    auto scene = simspark::SceneMessage(robot_type);
    if (!scene.ok()) return scene.status();
    KA_RETURN_IF_ERROR(SendAgent(*link, *scene));
    agents_.push_back(std::move(link));
    return Status::Ok();
  }

  // The newest agent has been beamed and has replied `cycles` times since.
  bool LastAgentSettled(long long cycles) const {
    return agents_.empty() || (agents_.back()->stage == 3 && agents_.back()->replies >= cycles + 2);
  }

  // The trainer starts the game clock: kick-off, then play on.
  Status StartGameClock() {
    KA_RETURN_IF_ERROR(SendMonitor(simspark::TrainerKickOff(simspark::Side::kLeft)));
    return SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn));
  }

  Status SendMonitor(const std::string& msg) {
    if (!monitor_.is_open()) return Status::Error("trainer commands need the monitor port");
    if (monitor_sent_.is_open()) KA_RETURN_IF_ERROR(monitor_sent_.Write(msg));
    return monitor_.Send(msg);
  }

  // Waits for and handles what the server sends next; an error when
  // nothing came within the timeout.
  Status Pump() {
    std::vector<Connection*> conns;
    for (auto& a : agents_) conns.push_back(&a->conn);
    if (monitor_.is_open()) conns.push_back(&monitor_);
    std::unique_ptr<bool[]> readable(new bool[conns.size()]());
    auto n = simspark::WaitReadable(conns.data(), static_cast<int>(conns.size()), server_.timeout_s, readable.get());
    if (!n.ok()) return n.status();
    if (*n == 0) return TimedOut();
    for (std::size_t i = 0; i < conns.size(); ++i) {
      if (!readable[i]) continue;
      KA_RETURN_IF_ERROR(conns[i]->ReadAvailable());
      if (i < agents_.size()) {
        KA_RETURN_IF_ERROR(DrainAgent(*agents_[i]));
      } else {
        KA_RETURN_IF_ERROR(DrainMonitor());
      }
    }
    return Status::Ok();
  }

  // After the end: reads the monitor until its clock reaches `game_time_s`
  // (its stream lags the agents' a little) or `max_wall_s` passes.
  void CatchUpMonitor(double game_time_s, double max_wall_s) {
    if (!monitor_.is_open()) return;
    const double end = WallNow() + max_wall_s;
    while (scene_.time_s() < game_time_s && WallNow() < end) {
      Connection* c = &monitor_;
      bool readable = false;
      auto n = simspark::WaitReadable(&c, 1, std::max(0.0, end - WallNow()), &readable);
      if (!n.ok() || *n == 0 || !monitor_.ReadAvailable().ok() || !DrainMonitor().ok()) return;
    }
  }

  // Messages after this holds are left unhandled: the session is over.
  void set_done(std::function<bool()> done) { done_ = std::move(done); }
  // Called after each message of the first agent is answered: what must
  // happen at a game time (the trainer's kick-off and balls) happens at
  // that message, however many messages one read brought.
  void set_on_clock(std::function<Status()> f) { on_clock_ = std::move(f); }
  // Replaces the agents' head-only reply (the walk probe drives every joint).
  void set_reply(std::function<std::string(const SimsparkAgent&)> f) { reply_ = std::move(f); }

  std::vector<std::unique_ptr<AgentLink>>& agents() { return agents_; }
  const simspark::MonitorScene& scene() const { return scene_; }
  TruthTimeline& truth() { return truth_; }
  long long monitor_messages() const { return monitor_messages_; }
  long long monitor_errors() const { return monitor_errors_; }
  long long full_state_requests() const { return full_state_requests_; }
  bool has_monitor() const { return monitor_.is_open(); }

  // Closes the lying spells still open at the end.
  void FinishReports() {
    for (auto& a : agents_)
      if (a->lying) a->report.monitor_fallen_s += scene_.time_s() - a->lying_since_s;
  }

 private:
  Status TimedOut() const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", server_.timeout_s);
    std::string m = std::string("timed out: the server sent nothing for ") + buf + " s";
    long long got = 0;
    for (const auto& a : agents_) got += a->agent->counts().messages;
    // a server in agent sync mode sends a message or two, then waits for (syn)
    if (!server_.sync && got > 0 && got < 50)
      m += " after " + std::to_string(got) +
           " messages; it seems to wait for (syn): a server in agent sync mode needs --sync";
    return Status::Error(m);
  }

  Status SendAgent(AgentLink& a, const std::string& msg) {
    if (a.sent.is_open()) KA_RETURN_IF_ERROR(a.sent.Write(msg));
    return a.conn.Send(msg);
  }

  Status DrainAgent(AgentLink& a) {
    for (;;) {
      if (done_ && done_()) return Status::Ok();
      std::string_view msg;
      auto got = a.conn.NextBuffered(&msg);
      if (!got.ok()) return got.status();
      if (!*got) return Status::Ok();
      // record first, then use; a message that does not decode is counted
      // (SessionCounts::parse_errors) and answered from the last good one
      if (a.recv.is_open()) KA_RETURN_IF_ERROR(a.recv.Write(msg));
      const bool decoded = a.agent->OnMessage(msg).ok();
      if (decoded && a.first_now < 0) a.first_now = a.agent->last().now_s.value_or(0);
      // start-up: init on the first message, beam on the next, then replies
      std::string reply;
      if (a.stage == 0) {
        auto init = simspark::InitMessage(a.unum, server_.team);
        if (!init.ok()) return init.status();
        reply = *init;
        a.stage = 1;
      } else {
        if (a.stage == 1) {
          reply = simspark::BeamMessage(a.beam.x, a.beam.y, a.beam.z);
          a.stage = 2;
        } else {
          a.stage = 3;
        }
        reply += reply_ ? reply_(*a.agent) : a.agent->Reply(false);
      }
      if (server_.sync) reply += simspark::SyncMessage();
      KA_RETURN_IF_ERROR(SendAgent(a, reply));
      ++a.replies;
      if (on_clock_ && &a == agents_.front().get()) KA_RETURN_IF_ERROR(on_clock_());
    }
  }

  Status DrainMonitor() {
    for (;;) {
      std::string_view msg;
      auto got = monitor_.NextBuffered(&msg);
      if (!got.ok()) return got.status();
      if (!*got) return Status::Ok();
      if (monitor_recv_.is_open()) KA_RETURN_IF_ERROR(monitor_recv_.Write(msg));
      ++monitor_messages_;
      const int full_before = scene_.full_frames();
      if (!scene_.Apply(msg).ok()) {
        // a delta that does not fit the scene (another monitor connecting as
        // a robot is made): skip it, ask for a full frame, go on
        ++monitor_errors_;
        if (skipped_since_request_ == 0 || skipped_since_request_ >= kFullStateRetryMessages) {
          KA_RETURN_IF_ERROR(SendMonitor(simspark::TrainerRequestFullState()));
          ++full_state_requests_;
          skipped_since_request_ = 0;
        }
        ++skipped_since_request_;
        continue;
      }
      if (scene_.full_frames() > full_before) skipped_since_request_ = 0;
      // the robots once per message, for the truth and the falls
      std::vector<simspark::RobotTruth> robots = scene_.Robots();
      WatchFalls(robots);
      truth_.Add(scene_, std::move(robots));
    }
  }

  // Upright or lying, for each of our robots, from the monitor's torso height.
  void WatchFalls(const std::vector<simspark::RobotTruth>& robots) {
    const double t = scene_.time_s();
    for (auto& a : agents_) {
      if (a->stage < 3) continue;
      const auto r = std::find_if(robots.begin(), robots.end(), [&](const simspark::RobotTruth& x) {
        return x.side == simspark::Side::kLeft && x.unum == a->unum;
      });
      if (r == robots.end()) continue;
      const bool lying = r->torso_m.z < kFallenTorsoHeightM;
      if (lying && !a->lying) {
        ++a->report.monitor_falls;
        a->lying_since_s = t;
      } else if (!lying && a->lying) {
        a->report.monitor_fallen_s += t - a->lying_since_s;
      }
      a->lying = lying;
    }
  }

  Config config_;
  SimsparkServerOptions server_;
  std::vector<std::unique_ptr<AgentLink>> agents_;
  Connection monitor_;
  TranscriptWriter monitor_recv_, monitor_sent_;
  simspark::MonitorScene scene_;
  TruthTimeline truth_;
  long long monitor_messages_ = 0, monitor_errors_ = 0, full_state_requests_ = 0;
  int skipped_since_request_ = 0;
  std::function<bool()> done_;
  std::function<Status()> on_clock_;
  std::function<std::string(const SimsparkAgent&)> reply_;
};

Status PrepareRecordDir(const SimsparkServerOptions& s) {
  return s.record_dir.empty() ? Status::Ok() : EnsureDirectory(s.record_dir);
}

// Cycles an agent runs after its beam before the next robot is made.
constexpr long long kSettleCyclesPerAgent = 25;  // 0.5 s: the beam acts two messages later; ours

// Once the newest robot stands where it was beamed, starts the game clock
// unless it runs already (a fresh server waits before kick-off); once.
Status KickOffWhenSettled(LiveSession& s, const SimsparkAgent& agent, bool* kicked_off) {
  if (*kicked_off || !s.LastAgentSettled(kSettleCyclesPerAgent)) return Status::Ok();
  *kicked_off = true;
  const auto& gs = agent.last().game_state;
  return gs && gs->game_time_s > 0 ? Status::Ok() : s.StartGameClock();
}

// The result of a session: counts, truth, reports, scores.
SimsparkLiveResult Collect(LiveSession& s, double wall0, const std::string& scenario, std::uint64_t seed,
                           const EvaluationOptions& eval) {
  s.FinishReports();
  SimsparkLiveResult r;
  AgentLink& a0 = *s.agents()[0];
  r.sim_seconds = a0.first_now >= 0 ? a0.agent->last().now_s.value_or(0) - a0.first_now : 0;
  r.wall_seconds = WallNow() - wall0;
  r.monitor_messages = s.monitor_messages();
  r.monitor_errors = s.monitor_errors();
  r.full_state_requests = s.full_state_requests();
  r.placements_s = eval.placements_s;
  std::vector<const SimsparkAgent*> agents;
  for (auto& l : s.agents()) agents.push_back(l->agent.get());
  if (!s.has_monitor()) {
    r.not_scored_because = "no monitor port (--monitor-port 0), so no ground truth";
  } else if (s.truth().samples().empty()) {
    r.not_scored_because = "the game clock never ran while the monitor was connected";
  } else {
    r.tracking = ScoreLiveAgents(agents, s.truth(), scenario, seed, eval, r.sim_seconds);
    if (r.tracking) r.tracking->wall_seconds = r.wall_seconds;
  }
  r.truth = s.truth();
  for (auto& l : s.agents()) {
    r.reports.push_back(l->report);
    r.agents.push_back(std::move(l->agent));
  }
  return r;
}

}  // namespace

std::optional<TrackResult> ScoreLiveAgents(const std::vector<const SimsparkAgent*>& agents, const TruthTimeline& truth,
                                           const std::string& scenario, std::uint64_t seed,
                                           const EvaluationOptions& eval, double sim_seconds) {
  if (truth.samples().empty() || agents.empty()) return std::nullopt;
  TrackResult tr;
  tr.options.scenario = scenario;
  tr.options.seed = seed;
  tr.options.runs = static_cast<int>(agents.size());
  tr.trackers = agents[0]->tracker_names();
  EvaluationOptions eo = eval;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    eo.keep_series = i == 0;
    tr.runs.push_back(Evaluate(*agents[i], truth, eo));
  }
  Summarize(tr);
  // the agents share one world: its time, not the sum of theirs
  tr.sim_seconds = sim_seconds;
  return tr;
}

Result<SimsparkLiveResult> RunSimsparkAgent(const Config& config, const SimsparkAgentOptions& opt) {
  if (!(opt.seconds > 0)) return Status::Error("--seconds must be positive");
  KA_RETURN_IF_ERROR(PrepareRecordDir(opt.server));
  const double wall0 = WallNow();
  LiveSession s(config, opt.server);
  KA_RETURN_IF_ERROR(s.OpenMonitor());
  KA_RETURN_IF_ERROR(s.AddAgent(opt.unum, {opt.beam_x_m, opt.beam_y_m, opt.beam_rot_deg}));
  // run until the simulated time is over (bounded by a wall-clock limit)
  const double wall_limit = 3 * opt.seconds + 60;
  AgentLink& a = *s.agents()[0];
  s.set_done([&a, &opt] { return a.first_now >= 0 && a.agent->last().now_s.value_or(0) - a.first_now >= opt.seconds; });
  bool kicked_off = false;
  for (;;) {
    KA_RETURN_IF_ERROR(s.Pump());
    const double now = a.agent->last().now_s.value_or(0);
    // with a monitor: once the robot stands where it was beamed, start the
    // game clock (without it nothing can be placed in time and scored)
    if (s.has_monitor()) KA_RETURN_IF_ERROR(KickOffWhenSettled(s, *a.agent, &kicked_off));
    if (a.first_now >= 0 && now - a.first_now >= opt.seconds) break;
    if (WallNow() - wall0 > wall_limit) return Status::Error("the server did not advance the simulation in time");
  }
  if (const auto& gs = a.agent->last().game_state) s.CatchUpMonitor(gs->game_time_s, 2.0);
  SimsparkLiveResult r = Collect(s, wall0, "simspark-agent", 0, EvaluationOptions{});
  r.kicked_off = kicked_off;
  return r;
}

Result<SimsparkLiveResult> RunSimsparkTrack(const Config& config, const SimsparkTrackOptions& opt) {
  if (opt.agents < 1 || opt.agents > 11) return Status::Error("--agents must be 1..11");
  if (opt.server.monitor_port == 0) return Status::Error("simspark track needs the monitor port for the trainer and the truth");
  KA_RETURN_IF_ERROR(config.Validate());
  KA_RETURN_IF_ERROR(PrepareRecordDir(opt.server));
  const StandingScenarioParams& st = config.standing;
  const double wall0 = WallNow();
  LiveSession s(config, opt.server);
  KA_RETURN_IF_ERROR(s.OpenMonitor());
  // the robots one at a time: each beamed and standing before the next is made
  auto beam = [&](int i) { return Vec3{st.robot_x_m, st.robot_y_m + opt.spacing_m * i, 0}; };
  KA_RETURN_IF_ERROR(s.AddAgent(1, beam(0)));

  // the balls: seeded positions, directions and speeds like passes
  Rng rng = Rng(opt.seed).Split(0x5153);
  bool kicked_off = false;
  double settle_until = -1, next_ball = 0;
  // the game time at kick-off: a server that has run before keeps its clock
  std::optional<double> game_t0;
  long long rolled = 0;
  EvaluationOptions eval;
  eval.exclude_after_placement_s = st.exclude_after_placement_s;
  const double wall_limit = 3 * st.duration_s + 60 + 10.0 * opt.agents;
  SimsparkAgent& first = *s.agents()[0]->agent;
  // over: duration_s of game time since the kick-off
  auto over = [&first, &st, &game_t0] {
    const auto& gs = first.last().game_state;
    return game_t0 && gs && gs->game_time_s >= *game_t0 + st.duration_s;
  };
  s.set_done(over);
  // the trainer, at the first agent's messages
  s.set_on_clock([&]() -> Status {
    const bool all_made = static_cast<int>(s.agents().size()) == opt.agents;
    bool all_running = all_made;
    for (auto& a : s.agents()) all_running = all_running && a->stage == 3;
    const double now = first.last().now_s.value_or(0);
    if (all_running && settle_until < 0) settle_until = now + opt.settle_s;
    const auto& gs = first.last().game_state;
    const double game_t = gs ? gs->game_time_s : 0;
    // kick-off, so that the game clock runs, then play on
    if (!kicked_off && settle_until >= 0 && now >= settle_until) {
      KA_RETURN_IF_ERROR(s.StartGameClock());
      kicked_off = true;
      game_t0 = game_t;
      next_ball = game_t;
    }
    // a new ball every interval, relative to the first robot's true pose
    if (kicked_off && game_t > 0 && game_t >= next_ball && game_t < *game_t0 + st.duration_s) {
      Pose2 base{{st.robot_x_m, st.robot_y_m}, 0};
      if (auto r = s.scene().Robot(simspark::Side::kLeft, 1)) base = r->pose;
      const double d = rng.Uniform(st.min_distance_m, st.max_distance_m),
                   ang = rng.Uniform(-st.max_bearing_rad, st.max_bearing_rad);
      const Vec2 p = ToGlobal(base, FromPolar(d, ang));
      const Vec2 v = FromPolar(rng.Uniform(st.min_speed_mps, st.max_speed_mps), rng.Uniform(-kPi, kPi));
      KA_RETURN_IF_ERROR(s.SendMonitor(simspark::TrainerBall({p.x, p.y, config.sim.ball.radius_m}, {v.x, v.y, 0})));
      eval.placements_s.push_back(game_t);
      ++rolled;
      next_ball = game_t + st.interval_s;
    }
    return Status::Ok();
  });
  for (;;) {
    KA_RETURN_IF_ERROR(s.Pump());
    // the next robot, once the last one stands where it was beamed
    if (static_cast<int>(s.agents().size()) < opt.agents && s.LastAgentSettled(kSettleCyclesPerAgent)) {
      const int i = static_cast<int>(s.agents().size());
      KA_RETURN_IF_ERROR(s.AddAgent(i + 1, beam(i)));
    }
    if (over()) break;
    if (WallNow() - wall0 > wall_limit) return Status::Error("the server did not advance the game clock in time");
  }
  s.CatchUpMonitor(*game_t0 + st.duration_s, 2.0);
  SimsparkLiveResult r = Collect(s, wall0, "simspark-standing", opt.seed, eval);
  r.balls_rolled = rolled;
  r.kicked_off = kicked_off;
  if (!r.tracking) return Status::Error("the monitor gave no ground truth while the game clock ran");
  return r;
}

namespace {
class ProbeContext : public BodyProbeContext {
 public:
  explicit ProbeContext(LiveSession& s) : s_(s) {}
  const simspark::MonitorScene& scene() const override { return s_.scene(); }
  Status SendTrainer(const std::string& command) override { return s_.SendMonitor(command); }
  const simspark::AgentMessage& last() const override { return s_.agents()[0]->agent->last(); }

 private:
  LiveSession& s_;
};
}  // namespace

Result<BodyProbeResult> RunSimsparkBody(const Config& config, const BodyProbeOptions& opt, const BodyControl& control) {
  if (opt.server.monitor_port == 0) return Status::Error("a motion probe needs the monitor port for the truth");
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  KA_RETURN_IF_ERROR(PrepareRecordDir(opt.server));
  const double wall0 = WallNow();
  LiveSession s(config, opt.server);
  KA_RETURN_IF_ERROR(s.OpenMonitor());
  KA_RETURN_IF_ERROR(s.AddAgent(1, {opt.beam_x_m, opt.beam_y_m, opt.beam_rot_deg}, opt.robot_type));
  AgentLink& a = *s.agents()[0];
  ProbeContext ctx(s);
  motion::BodyController body(*model, config.walk.cycle_s);
  motion::BodySensors sensed;
  motion::BodyPose target;
  bool running = true, kicked_off = false;
  Status control_error = Status::Ok();
  s.set_reply([&](const SimsparkAgent& agent) {
    live::ReadBody(agent.last(), &sensed);
    if (running) running = control(sensed, ctx, &target);
    return live::HingeSpeedsMessage(body.hinges(), body.Command(target, sensed.joints));
  });
  s.set_done([&] { return !running; });
  const double wall_limit = 3 * opt.max_seconds + 60;
  while (running) {
    KA_RETURN_IF_ERROR(s.Pump());
    KA_RETURN_IF_ERROR(KickOffWhenSettled(s, *a.agent, &kicked_off));
    if (a.first_now >= 0 && a.agent->last().now_s.value_or(0) - a.first_now >= opt.max_seconds) break;
    if (WallNow() - wall0 > wall_limit) return Status::Error("the server did not advance the simulation in time");
  }
  s.FinishReports();
  BodyProbeResult r;
  r.sim_seconds = a.first_now >= 0 ? a.agent->last().now_s.value_or(0) - a.first_now : 0;
  r.wall_seconds = WallNow() - wall0;
  r.monitor_falls = a.report.monitor_falls;
  r.accelerometer_falls = a.agent->counts().falls;
  return r;
}

Result<SimsparkWalkResult> RunSimsparkWalk(const Config& config, const SimsparkWalkOptions& opt) {
  if (!(opt.seconds > 0) || opt.random_s < 0) return Status::Error("--seconds and --random must be positive");
  if (!(opt.hold_min_s > 0 && opt.hold_max_s >= opt.hold_min_s)) return Status::Error("bad command hold times");
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  KA_RETURN_IF_ERROR(config.walk.Validate());
  const motion::WalkParams& wp = config.walk;
  motion::Walk walk(*model, wp);
  const bool random = opt.random_s > 0;
  const double duration = random ? opt.random_s : opt.seconds;
  Rng rng = Rng(opt.seed).Split(0x57414c4b);
  motion::WalkRequest command{opt.vx_mps, opt.vy_mps, opt.omega_rps};
  SimsparkWalkResult res;
  WalkTally tally;
  double t0 = -1, walked = 0, next_command = 0, settle_until = opt.stand_s;
  bool in_segment = false;
  BodyProbeOptions po;
  po.server = opt.server;
  po.robot_type = opt.robot_type;
  po.beam_x_m = opt.beam_x_m;
  po.beam_y_m = opt.beam_y_m;
  po.max_seconds = opt.stand_s + 2 * duration + 60;  // standing again after falls is not walking time
  Status trainer = Status::Ok();
  auto probe = RunSimsparkBody(config, po, [&](const motion::BodySensors& b, BodyProbeContext& ctx, motion::BodyPose* target) {
    if (t0 < 0) t0 = b.time_s;
    const double t = b.time_s - t0;
    const auto robot = ctx.scene().Robot(simspark::Side::kLeft, 1);
    if (t >= settle_until && robot) {
      if (random && walked >= next_command) {
        command = RandomWalkCommand(rng, wp);
        next_command = walked + rng.Uniform(opt.hold_min_s, opt.hold_max_s);
        in_segment = false;
      }
      if (!in_segment) tally.Begin(command, robot->pose);
      in_segment = true;
      walk.Step(command, opt.no_feedback ? nullptr : &b);
      walked += wp.cycle_s;
      tally.Add(robot->pose, walk.odometry(), wp.cycle_s);
      res.ik_failures += walk.ik_ok() ? 0 : 1;
      res.min_torso_z_m = std::min(res.min_torso_z_m, robot->torso_m.z);
      // fallen or off the field: the trainer puts it back upright and it stands again
      const bool fell = robot->torso_m.z < kFallenTorsoHeightM;
      const bool away = std::abs(robot->torso_m.x) > 12 || std::abs(robot->torso_m.y) > 8;  // the field is 30 x 20 m
      if (fell || away) {
        res.falls += fell ? 1 : 0;
        ++res.replacements;
        tally.End();
        in_segment = false;
        const Vec2 at = away ? Vec2{0, 0} : robot->pose.p;
        auto move = simspark::TrainerAgent(simspark::Side::kLeft, 1, {at.x, at.y, 0.4}, robot->pose.theta / kDegToRad);
        trainer = move.ok() ? ctx.SendTrainer(*move) : move.status();
        walk = motion::Walk(*model, wp);
        settle_until = t + opt.stand_s + 0.5;  // 0.5 s to land; ours
      }
    }
    target->legs = walk.legs();
    // arms down (UT Austin Villa's -90 degree shoulder pitch, nao-motion-facts.md 1.5), a little
    // away from the body, the head looking a little down; ours
    target->up(motion::kLeftShoulderPitch) = target->up(motion::kRightShoulderPitch) = -1.5708;
    target->up(motion::kLeftShoulderRoll) = 0.15;
    target->up(motion::kRightShoulderRoll) = -0.15;
    target->up(motion::kNeckPitch) = -0.3;
    return trainer.ok() && walked < duration - 1e-9;
  });
  if (!probe.ok()) return probe.status();
  KA_RETURN_IF_ERROR(trainer);
  tally.End();
  res.wall_seconds = probe->wall_seconds;
  res.sim_seconds = probe->sim_seconds;
  res.walk_seconds = tally.seconds();
  res.segments = tally.segments();
  if (!res.segments.empty()) {
    const WalkSegment& s = res.segments.front();
    res.true_dx_m = s.truth.p.x;
    res.true_dy_m = s.truth.p.y;
    res.true_dtheta_rad = s.truth.theta;
    res.odometry_x_m = s.odometry.p.x;
    res.odometry_y_m = s.odometry.p.y;
    res.odometry_theta_rad = s.odometry.theta;
  }
  const Pose2 v = tally.MeanTrueVelocity();
  res.mean_vx_mps = v.p.x;
  res.mean_vy_mps = v.p.y;
  res.mean_omega_rps = v.theta;
  res.odometry_error_m = tally.MeanOdometryErrorM();
  res.odometry_error_per_m = tally.OdometryErrorPerMetre();
  res.odometry_yaw_error_rad = tally.MeanOdometryYawErrorRad();
  res.accelerometer_falls = probe->accelerometer_falls;
  return res;
}

nlohmann::json LiveSessionJson(const SimsparkLiveResult& r) {
  nlohmann::json j;
  j["agents"] = nlohmann::json::array();
  long long falls = 0;
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const SessionCounts& c = r.agents[i]->counts();
    const LiveAgentReport rep = i < r.reports.size() ? r.reports[i] : LiveAgentReport{};
    nlohmann::json search = nullptr;
    if (!r.placements_s.empty()) {
      const BallSearchStats b = SearchStats(*r.agents[i], r.truth, r.placements_s);
      search = {{"placed", b.placed}, {"found", b.found}, {"never_found", b.placed - b.found}};
      if (b.found > 0) {
        search["mean_s"] = b.mean_s;
        search["median_s"] = b.median_s;
        search["max_s"] = b.max_s;
      }
    }
    j["agents"].push_back({{"unum", r.agents[i]->unum()},
                           {"ball_search", search},
                           {"messages", c.messages},
                           {"see_messages", c.see_messages},
                           {"ball_percepts", c.ball_percepts},
                           {"hear_messages", c.hear_messages},
                           {"parse_errors", c.parse_errors},
                           {"bad_see_objects", c.bad_see_objects},
                           {"falls_accelerometer", c.falls},
                           {"falls_monitor", rep.monitor_falls},
                           {"fallen_s_monitor", rep.monitor_fallen_s}});
    falls += std::max(c.falls, rep.monitor_falls);
  }
  j["falls"] = falls;
  j["monitor_messages"] = r.monitor_messages;
  j["monitor_errors"] = r.monitor_errors;
  j["full_state_requests"] = r.full_state_requests;
  j["kicked_off"] = r.kicked_off;
  j["scored"] = r.tracking.has_value();
  if (!r.tracking) j["not_scored_because"] = r.not_scored_because;
  return j;
}

std::vector<std::string> LiveWarnings(const SimsparkLiveResult& r) {
  std::vector<std::string> w;
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const long long acc = r.agents[i]->counts().falls;
    const long long mon = i < r.reports.size() ? r.reports[i].monitor_falls : 0;
    if (acc > 0 || mon > 0)
      w.push_back("warning: robot " + std::to_string(i + 1) + " fell (" + std::to_string(mon) + " times by the monitor, " +
                  std::to_string(acc) + " by its accelerometer); its errors include the time it lay");
  }
  if (!r.tracking) w.push_back("nothing scored: " + r.not_scored_because);
  return w;
}

nlohmann::json SimsparkAgentSummary(const SimsparkLiveResult& r, const SimsparkAgentOptions& opt,
                                    const std::vector<std::string>& overrides) {
  nlohmann::json j = RunMetadata("simspark agent", 0, overrides);
  j.erase("seed");
  j["server"] = {{"host", opt.server.host}, {"agent_port", opt.server.agent_port},
                 {"monitor_port", opt.server.monitor_port}, {"sync", opt.server.sync}};
  j["team"] = opt.server.team;
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["speed_x_realtime"] = OrNull(r.wall_seconds > 0, r.sim_seconds / r.wall_seconds);
  if (!r.agents.empty()) {
    const SessionCounts& c = r.agents[0]->counts();
    j["unum"] = r.agents[0]->unum();
    j["messages"] = c.messages;
    j["see_messages"] = c.see_messages;
    j["ball_percepts"] = c.ball_percepts;
    j["hear_messages"] = c.hear_messages;
    j["parse_errors"] = c.parse_errors;
    j["bad_see_objects"] = c.bad_see_objects;
  }
  for (auto& [k, v] : LiveSessionJson(r).items()) j[k] = v;
  if (r.tracking) {
    j["scored_cycles"] = r.tracking->runs.empty() ? 0 : r.tracking->runs[0].cycles;
    for (const TrackerSummary& s : r.tracking->summary)
      j["trackers"][s.name] = {{"mae_x_m", s.mae_x_m},           {"mae_y_m", s.mae_y_m},
                               {"rmse_m", s.rmse_m},             {"inview_mae_x_m", s.inview_mae_x_m},
                               {"inview_mae_y_m", s.inview_mae_y_m}};
  }
  return j;
}

}  // namespace ka::exp
