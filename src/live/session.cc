#include "live/session.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/io.h"
#include "simspark/effectors.h"

namespace ka::live {

namespace {
// Messages a monitor may skip before its (reqfullstate) is sent again.
constexpr int kFullStateRetryMessages = 25;  // one second of the 25 Hz stream; ours
using simspark::Connection;
using simspark::TranscriptWriter;
}  // namespace

double WallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Status LiveSession::OpenMonitor() {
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

Status LiveSession::AddAgent(int unum, Vec3 beam, int robot_type, std::unique_ptr<NaoAgent> agent,
                             const std::string& team, simspark::Side side) {
  auto link = std::make_unique<AgentLink>();
  link->unum = unum;
  link->team = team.empty() ? server_.team : team;
  link->side = side;
  link->beam = beam;
  link->report.unum = unum;
  link->agent = std::move(agent);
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

bool LiveSession::LastAgentSettled(long long cycles) const {
  return agents_.empty() || (agents_.back()->stage == 3 && agents_.back()->replies >= cycles + 2);
}

Status LiveSession::StartGameClock() {
  KA_RETURN_IF_ERROR(SendMonitor(simspark::TrainerKickOff(simspark::Side::kLeft)));
  return SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn));
}

Status LiveSession::SendMonitor(const std::string& msg) {
  if (!monitor_.is_open()) return Status::Error("trainer commands need the monitor port");
  if (monitor_sent_.is_open()) KA_RETURN_IF_ERROR(monitor_sent_.Write(msg));
  return monitor_.Send(msg);
}

Status LiveSession::Pump() {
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

void LiveSession::CatchUpMonitor(double game_time_s, double max_wall_s) {
  if (!monitor_.is_open()) return;
  const double end = WallNow() + max_wall_s;
  while (scene_.time_s() < game_time_s && WallNow() < end) {
    Connection* c = &monitor_;
    bool readable = false;
    auto n = simspark::WaitReadable(&c, 1, std::max(0.0, end - WallNow()), &readable);
    if (!n.ok() || *n == 0 || !monitor_.ReadAvailable().ok() || !DrainMonitor().ok()) return;
  }
}

void LiveSession::FinishReports() {
  for (auto& a : agents_)
    if (a->lying) a->report.monitor_fallen_s += std::max(0.0, a->lying_last_s - a->lying_since_s);
}

Status LiveSession::TimedOut() const {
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

Status LiveSession::SendAgent(AgentLink& a, const std::string& msg) {
  if (a.sent.is_open()) KA_RETURN_IF_ERROR(a.sent.Write(msg));
  return a.conn.Send(msg);
}

Status LiveSession::DrainAgent(AgentLink& a) {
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
      auto init = simspark::InitMessage(a.unum, a.team);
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
      reply += reply_ ? reply_(*a.agent) : a.agent->Reply();
    }
    if (server_.sync) reply += simspark::SyncMessage();
    KA_RETURN_IF_ERROR(SendAgent(a, reply));
    ++a.replies;
    if (on_clock_ && &a == agents_.front().get()) KA_RETURN_IF_ERROR(on_clock_());
  }
}

Status LiveSession::DrainMonitor() {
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

void LiveSession::WatchFalls(const std::vector<simspark::RobotTruth>& robots) {
  const double t = scene_.time_s();
  for (auto& a : agents_) {
    if (a->stage < 3) continue;
    const auto r = std::find_if(robots.begin(), robots.end(), [&](const simspark::RobotTruth& x) {
      return x.side == a->side && x.unum == a->unum;
    });
    if (r == robots.end()) continue;
    const bool lying = r->torso_m.z < kFallenTorsoHeightM;
    // a trainer that sets the clock back (a new run) ends the spell so far and starts it anew
    if (a->lying && t < a->lying_since_s) {
      a->report.monitor_fallen_s += a->lying_last_s - a->lying_since_s;
      a->lying_since_s = t;
    }
    a->lying_last_s = t;
    if (lying && !a->lying) {
      ++a->report.monitor_falls;
      a->lying_since_s = t;
    } else if (!lying && a->lying) {
      a->report.monitor_fallen_s += t - a->lying_since_s;
    }
    a->lying = lying;
  }
}

Status PrepareRecordDir(const ServerOptions& s) {
  return s.record_dir.empty() ? Status::Ok() : EnsureDirectory(s.record_dir);
}

Result<bool> TrainerPause::Step(LiveSession& s, double now_s, double game_time_s, bool motion_busy) {
  return Step([&s](const std::string& m) { return s.SendMonitor(m); }, s.scene().time_s(), now_s, game_time_s, motion_busy);
}

Result<bool> TrainerPause::Step(const std::function<Status(const std::string&)>& send, double monitor_time_s, double now_s,
                                double game_time_s, bool motion_busy) {
  if (since_s_ < 0) since_s_ = now_s;
  // the robots stand
  if (stopping_) {
    if ((now_s - since_s_ >= kStopS && !motion_busy) || now_s - since_s_ >= kStopMaxS) {
      stopping_ = false;
      since_s_ = -1;
    }
    return false;
  }
  // the clock back to 0, until both clocks show it
  if (!reset_sent_) {
    KA_RETURN_IF_ERROR(send("(time 0)"));
    reset_sent_ = true;
    return false;
  }
  if (game_time_s < 5.0 && monitor_time_s <= game_time_s + 0.05) return true;
  if (now_s - since_s_ > kClockResetMaxS)
    return Status::Error("the server did not set its clock back for the next run (trainer command (time 0))");
  return false;
}

Status KickOffWhenSettled(LiveSession& s, const NaoAgent& agent, bool* kicked_off) {
  if (*kicked_off || !s.LastAgentSettled(kSettleCyclesPerAgent)) return Status::Ok();
  *kicked_off = true;
  const auto& gs = agent.last().game_state;
  return gs && gs->game_time_s > 0 ? Status::Ok() : s.StartGameClock();
}

}  // namespace ka::live
