// Test helper: a small reactive stand-in for rcssserver3d that the whole
// `simspark keepaway` loop (RunSimsparkKeepaway: its sockets, the live
// session's handshake, the trainer, the referee) can run against, in a
// thread on two ephemeral loopback ports.
//
// It accepts the monitor connection and then every agent connection the run
// opens, and plays 20 ms cycles: each cycle it applies the trainer commands
// that came on the monitor port, advances its clocks and its ball, sends the
// monitor a full frame (monitor_frame_for_test.h) showing the ball and every
// robot made so far, sends each agent a message in the server's recorded form
// (testdata/simspark/agent_solo_alpha.txt: time, GS, GYR, ACC and the 22 HJ of
// a standing type-0 Nao) and waits for every agent's reply before the next
// cycle. Paced by the replies, not by wall time, it runs as fast as the
// agents answer and as slowly as a loaded machine needs.
//
// What it reacts to is what the trainer sends (KeepawayPlacementCommands,
// TrainerPause): `(time 0)` sets its game clock back, `(agent ...(move ...))`
// puts a robot, `(ball (pos ...)(vel ...))` puts the ball (it then rolls with
// its velocity and slows down), `(playMode ...)` and `(kickOff ...)` set the
// play mode (the game clock stands before the kick-off, as the server's).
// Robots stay where they were put: the agents' hinge speeds move nothing.
// Each ball placement starts an episode, and the episode's script
// (FakeEpisodeScript, by placement order) then ends it: the ball kicked out
// of the region, the taker put onto the ball, or the game clock stopped.
#pragma once

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "exp/monitor_frame_for_test.h"
#include "geometry/geometry.h"
#include "simspark/framing.h"
#include "simspark/perceptors.h"
#include "simspark/sexp.h"

namespace ka::exp::testing {

// How the fake world ends an episode, `after_s` of game time after the
// monitor first showed its placement.
struct FakeEpisodeScript {
  enum class End {
    kKickOut,      // the ball is kicked straight away from the region's centre (so past no taker) and rolls out
    kTakerOnBall,  // taker 1 is put onto the ball: a touch
    kClockStops,   // the game clock stands still from then on (the agents' `now` runs on)
  };
  End end = End::kKickOut;
  double after_s = 0.5;
  double kick_mps = 6;  // kKickOut: the ball's speed
};

// One episode as the fake world saw it: the placement the trainer commanded
// (unum order; headings from the move's angle) and the game times the
// monitor first showed it and its end (-1: not reached).
struct FakeEpisodeSeen {
  std::vector<Pose2> keepers, takers;
  Vec2 ball;
  Vec2 ball_vel;
  double placed_s = -1;
  double ended_s = -1;
};

struct FakeWorldOptions {
  double cycle_s = 0.02;            // s, SimSpark's cycle
  double region_half_m = 3.0;       // m, the keepaway region's half sides (KeepawayParams' 6 x 6 m)
  double touch_m = 0.16;            // m, a taker's touch (KeepawayParams::touch_distance_m): where the script puts it is nearer
  double ball_decel_mps2 = 1.0;     // m/s^2, the rolling ball slows down this much
  double wait_s = 30.0;             // s of wall time any one wait (a connection, a reply) may take before the world gives up
  long long max_cycles = 4000;      // cycles the world plays at most: a run that never ends fails instead of hanging
  double stalled_cycle_wall_s = 0.01;  // s of wall time a cycle takes once the clock stopped (a stalled server still talks)
};

class FakeKeepawayWorld {
 public:
  explicit FakeKeepawayWorld(std::vector<FakeEpisodeScript> scripts, FakeWorldOptions o = {})
      : o_(o), scripts_(std::move(scripts)) {
    agent_listen_ = Listen(&agent_port_);
    monitor_listen_ = Listen(&monitor_port_);
  }
  ~FakeKeepawayWorld() {
    Stop();
    for (int fd : {agent_listen_, monitor_listen_})
      if (fd >= 0) ::close(fd);
  }
  FakeKeepawayWorld(const FakeKeepawayWorld&) = delete;
  FakeKeepawayWorld& operator=(const FakeKeepawayWorld&) = delete;

  bool ok() const { return agent_listen_ >= 0 && monitor_listen_ >= 0; }
  int agent_port() const { return agent_port_; }
  int monitor_port() const { return monitor_port_; }

  // Plays in a thread until the run closes its connections (or a wait or
  // the cycle limit runs out).
  void Start() {
    thread_ = std::thread([this] {
      Run();
      CloseAll();
    });
  }
  // The run is over: what the world still waits for will not come. Ends its waits and joins it.
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  // What the world saw (read them after Stop).
  const std::vector<FakeEpisodeSeen>& episodes() const { return episodes_; }
  const std::vector<std::string>& monitor_commands() const { return commands_; }
  // Things the run did that rcssserver3d would not take, and the world's own failures; empty when all went well.
  const std::vector<std::string>& problems() const { return problems_; }
  int agents_connected() const { return static_cast<int>(agents_.size()); }
  long long cycles() const { return cycles_; }
  // Replies without (syn) at their end (a sync-mode server would wait for ever).
  long long replies_without_syn() const { return no_syn_; }

 private:
  struct Robot {
    simspark::Side side = simspark::Side::kNone;
    int unum = 0;
    bool made = false;  // init received: the robot is in the scene
    Vec2 pos;
    double heading = 0;
  };
  struct Agent {
    int fd = -1;
    simspark::FrameDecoder in;
    Robot robot;
    bool gs_sent = false;  // the first GS after the init names unum and side
  };

  static int Listen(int* port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return -1;
    int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 16) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      ::close(fd);
      return -1;
    }
    *port = ntohs(a.sin_port);
    return fd;
  }

  // Waits up to `wait_s` (in short slices, so that the destructor's stop is heard) for `fd` to be readable.
  bool WaitReadable(int fd, double wait_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    for (;;) {
      pollfd p{fd, POLLIN, 0};
      const int n = ::poll(&p, 1, 50);
      if (n > 0) return true;  // data or the peer's close: read either, stopped or not
      if (n < 0 && errno != EINTR) return false;
      if (stop_ || std::chrono::steady_clock::now() >= end) return false;
    }
  }

  int Accept(int listen_fd, double wait_s) {
    if (!WaitReadable(listen_fd, wait_s)) return -1;
    return ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
  }

  static bool Send(int fd, std::string_view payload) {
    const std::string f = simspark::EncodeFrame(payload);
    std::size_t sent = 0;
    while (sent < f.size()) {
      const ssize_t n = ::send(fd, f.data() + sent, f.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }

  // Reads what `fd` has now into `in` without waiting; false when the peer closed.
  static bool ReadSome(int fd, simspark::FrameDecoder* in) {
    char buf[8192];
    for (;;) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        in->Append(std::string_view(buf, static_cast<std::size_t>(n)));
        continue;
      }
      if (n == 0) return false;
      return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
    }
  }

  // The next whole message of `fd`, waiting for it; false when the peer closed or nothing came in time.
  bool NextMessage(int fd, simspark::FrameDecoder* in, std::string* msg) {
    for (;;) {
      std::string_view v;
      const simspark::FrameResult r = in->Next(&v);
      if (r == simspark::FrameResult::kFrame) {
        msg->assign(v);
        return true;
      }
      if (r == simspark::FrameResult::kOversized) {
        problems_.push_back("an oversized frame");
        return false;
      }
      if (!WaitReadable(fd, o_.wait_s)) {
        if (!stop_) problems_.push_back("nothing came within the wait");
        return false;
      }
      if (!ReadSome(fd, in)) {
        // what was read before the close may still hold a message
        if (in->Next(&v) == simspark::FrameResult::kFrame) {
          msg->assign(v);
          return true;
        }
        return false;
      }
    }
  }

  void Run() {
    monitor_fd_ = Accept(monitor_listen_, o_.wait_s);
    if (monitor_fd_ < 0) {
      problems_.push_back("no monitor connection");
      return;
    }
    for (; cycles_ < o_.max_cycles && !stop_; ++cycles_) {
      // a new robot: the run connects one at a time and sends its (scene ...) first
      for (;;) {
        const bool first = agents_.empty();
        pollfd p{agent_listen_, POLLIN, 0};
        if (!first && ::poll(&p, 1, 0) <= 0) break;
        const int fd = Accept(agent_listen_, o_.wait_s);
        if (fd < 0 && first) {
          problems_.push_back("no agent connection");
          return;
        }
        if (fd < 0) break;
        auto a = std::make_unique<Agent>();
        a->fd = fd;
        std::string scene;
        if (!NextMessage(fd, &a->in, &scene) || scene.rfind("(scene ", 0) != 0) {
          problems_.push_back("an agent's first message is not (scene ...): " + scene);
          ::close(fd);
          return;
        }
        agents_.push_back(std::move(a));
      }
      if (!ApplyMonitorCommands()) return;
      Advance();
      if (!Send(monitor_fd_, MonitorFrame())) return;
      for (auto& a : agents_)
        if (!Send(a->fd, AgentText(*a))) return;
      // lock step: every agent answers this cycle before the next one
      for (auto& a : agents_) {
        std::string reply;
        if (!NextMessage(a->fd, &a->in, &reply)) return;  // the run is over (or stuck: a problem)
        TakeReply(*a, reply);
      }
      if (clock_stopped_)
        std::this_thread::sleep_for(std::chrono::duration<double>(o_.stalled_cycle_wall_s));
    }
    if (cycles_ >= o_.max_cycles) problems_.push_back("the cycle limit ran out");
  }

  void CloseAll() {
    for (auto& a : agents_) {
      if (a->fd >= 0) ::close(a->fd);
      a->fd = -1;
    }
    if (monitor_fd_ >= 0) ::close(monitor_fd_);
    monitor_fd_ = -1;
  }

  double game_s() const { return static_cast<double>(game_cycles_) * o_.cycle_s; }
  double now_s() const { return static_cast<double>(now_cycles_) * o_.cycle_s; }

  Robot* FindRobot(simspark::Side side, int unum) {
    for (auto& a : agents_)
      if (a->robot.made && a->robot.side == side && a->robot.unum == unum) return &a->robot;
    return nullptr;
  }

  // The trainer's commands that came since the last cycle, in order; false when the monitor closed.
  bool ApplyMonitorCommands() {
    const bool open = ReadSome(monitor_fd_, &monitor_in_);
    std::string_view v;
    while (monitor_in_.Next(&v) == simspark::FrameResult::kFrame) {
      const std::string msg(v);
      commands_.push_back(msg);
      simspark::SexpDoc doc;
      if (!doc.Parse(msg).ok()) {
        problems_.push_back("a monitor command that does not parse: " + msg);
        continue;
      }
      for (simspark::SexpView c = doc.root(); c.valid(); c = c.next()) ApplyCommand(c, msg);
    }
    return open;
  }

  static bool Numbers(simspark::SexpView list, double* out, int n) {
    if (list.size() != n + 1) return false;
    simspark::SexpView e = list.at(1);
    for (int i = 0; i < n; ++i, e = e.next())
      if (!e.is_atom() || !simspark::AtomToDouble(e.atom(), &out[i])) return false;
    return true;
  }

  void ApplyCommand(simspark::SexpView c, const std::string& msg) {
    const std::string_view head = c.head();
    if (head == "time") {
      double t = 0;
      if (!Numbers(c, &t, 1)) return problems_.push_back("bad (time ...): " + msg);
      game_cycles_ = std::llround(t / o_.cycle_s);
    } else if (head == "playMode") {
      const auto m = simspark::ParsePlayMode(c.at(1).atom());
      if (m == simspark::ServerPlayMode::kUnknown) return problems_.push_back("unknown play mode: " + msg);
      play_mode_ = m;
    } else if (head == "kickOff") {
      const std::string_view side = c.at(1).atom();
      if (side != "Left" && side != "Right") return problems_.push_back("bad (kickOff ...): " + msg);
      play_mode_ = side == "Left" ? simspark::ServerPlayMode::kKickOffLeft : simspark::ServerPlayMode::kKickOffRight;
    } else if (head == "agent") {
      const std::string_view team = c.find("team").at(1).atom();
      int unum = 0;
      double m[4];
      if ((team != "Left" && team != "Right") || !simspark::AtomToInt(c.find("unum").at(1).atom(), &unum) ||
          !Numbers(c.find("move"), m, 4))
        return problems_.push_back("bad (agent ...): " + msg);
      const simspark::Side side = team == "Left" ? simspark::Side::kLeft : simspark::Side::kRight;
      Robot* r = FindRobot(side, unum);
      if (r == nullptr) return problems_.push_back("a move of a robot not in the scene: " + msg);
      // the move's angle is the heading less 90 degrees (TrainerAgentHeading)
      r->pos = {m[0], m[1]};
      r->heading = (m[3] + 90.0) * kDegToRad;
      auto& seen = side == simspark::Side::kLeft ? pending_.keepers : pending_.takers;
      if (static_cast<int>(seen.size()) < unum) seen.resize(static_cast<std::size_t>(unum));
      seen[static_cast<std::size_t>(unum - 1)] = Pose2{r->pos, r->heading};
    } else if (head == "ball") {
      double p[3], vel[3];
      if (!Numbers(c.find("pos"), p, 3) || !Numbers(c.find("vel"), vel, 3)) return problems_.push_back("bad (ball ...): " + msg);
      ball_ = {p[0], p[1]};
      ball_vel_ = {vel[0], vel[1]};
      // a ball placement starts the next episode, with the robots' moves since the last one
      pending_.ball = ball_;
      pending_.ball_vel = ball_vel_;
      episodes_.push_back(pending_);
      pending_ = FakeEpisodeSeen{};
      show_placement_ = true;
      scripted_ = false;
    } else if (head == "reqfullstate") {
      // every frame is a full one
    } else {
      problems_.push_back("an unknown monitor command: " + msg);
    }
  }

  // One cycle of the world: the clocks, the ball, the episode's script.
  void Advance() {
    ++now_cycles_;
    if (!clock_stopped_ && play_mode_ != simspark::ServerPlayMode::kBeforeKickOff) ++game_cycles_;
    const double dt = o_.cycle_s;
    const double speed = Norm(ball_vel_);
    if (speed > 0) {
      ball_ = ball_ + ball_vel_ * dt;
      const double slower = std::max(0.0, speed - o_.ball_decel_mps2 * dt);
      ball_vel_ = ball_vel_ * (slower / speed);
    }
    if (episodes_.empty()) return;
    FakeEpisodeSeen& e = episodes_.back();
    // the placement is shown from this cycle's frame on
    if (show_placement_) {
      e.placed_s = game_s();
      show_placement_ = false;
    }
    const std::size_t index = episodes_.size() - 1;
    if (!scripted_ && index < scripts_.size() && game_s() - e.placed_s >= scripts_[index].after_s - 1e-9) {
      scripted_ = true;
      const FakeEpisodeScript& s = scripts_[index];
      switch (s.end) {
        case FakeEpisodeScript::End::kKickOut:
          ball_vel_ = Norm(ball_) > 0 ? ball_ * (s.kick_mps / Norm(ball_)) : Vec2{s.kick_mps, 0};
          break;
        case FakeEpisodeScript::End::kTakerOnBall:
          if (Robot* t = FindRobot(simspark::Side::kRight, 1)) t->pos = ball_ + Vec2{0.05, 0};
          break;
        case FakeEpisodeScript::End::kClockStops: clock_stopped_ = true; break;
      }
    }
    // the end as this cycle's frame shows it
    if (e.ended_s < 0 && !clock_stopped_) {
      bool ended = std::abs(ball_.x) > o_.region_half_m || std::abs(ball_.y) > o_.region_half_m;
      for (auto& a : agents_)
        if (a->robot.made && a->robot.side == simspark::Side::kRight && Distance(a->robot.pos, ball_) <= o_.touch_m)
          ended = true;
      if (ended) e.ended_s = game_s();
    }
  }

  // A full frame; its header's play mode is always PlayOn (the trainer reads the agents' GS, not it).
  std::string MonitorFrame() const {
    std::vector<Vec2> keepers, takers;
    // the robots in unum order, as Frame numbers them (the run makes them in that order)
    for (simspark::Side side : {simspark::Side::kLeft, simspark::Side::kRight})
      for (int unum = 1; unum <= 11; ++unum)
        for (const auto& a : agents_)
          if (a->robot.made && a->robot.side == side && a->robot.unum == unum)
            (side == simspark::Side::kLeft ? keepers : takers).push_back(a->robot.pos);
    return Frame(game_s(), ball_, keepers, takers);
  }

  std::string AgentText(Agent& a) {
    char head[160];
    std::snprintf(head, sizeof head, "(time (now %.2f))(GS ", now_s());
    std::string s = head;
    if (a.robot.made && !a.gs_sent) {
      s += "(unum " + std::to_string(a.robot.unum) + ") (team " + (a.robot.side == simspark::Side::kLeft ? "left" : "right") +
           ") ";
      a.gs_sent = true;
    }
    std::snprintf(head, sizeof head, "(sl 0) (sr 0) (t %.2f) (pm ", game_s());
    s += head;
    s += simspark::PlayModeName(play_mode_);
    // standing still and upright: no turn, gravity along the torso's z
    s += "))(GYR (n torso) (rt 0.00 0.00 0.00))(ACC (n torso) (a 0.00 0.00 9.81))";
    for (const char* j : {"hj1", "hj2", "raj1", "raj2", "raj3", "raj4", "laj1", "laj2", "laj3", "laj4", "rlj1",
                          "rlj2", "rlj3", "rlj4", "rlj5", "rlj6", "llj1", "llj2", "llj3", "llj4", "llj5", "llj6"})
      s += std::string("(HJ (n ") + j + ") (ax 0.00))";
    return s;
  }

  // An agent's reply: its init makes the robot (the first team to join plays on the left), its beam puts it.
  void TakeReply(Agent& a, const std::string& reply) {
    if (reply.size() < 5 || reply.compare(reply.size() - 5, 5, "(syn)") != 0) ++no_syn_;
    simspark::SexpDoc doc;
    if (!doc.Parse(reply).ok()) return problems_.push_back("an agent reply that does not parse: " + reply);
    for (simspark::SexpView c = doc.root(); c.valid(); c = c.next()) {
      if (c.head() == "init") {
        const std::string team(c.find("teamname").at(1).atom());
        if (left_team_.empty()) left_team_ = team;
        if (!simspark::AtomToInt(c.find("unum").at(1).atom(), &a.robot.unum) || a.robot.unum < 1)
          return problems_.push_back("an init without a uniform number: " + reply);
        a.robot.side = team == left_team_ ? simspark::Side::kLeft : simspark::Side::kRight;
        if (FindRobot(a.robot.side, a.robot.unum)) return problems_.push_back("two robots of one number: " + reply);
        a.robot.made = true;
        a.robot.pos = {-static_cast<double>(a.robot.unum), a.robot.side == simspark::Side::kLeft ? -9.0 : 9.0};
      } else if (c.head() == "beam") {
        double b[3];
        if (!a.robot.made || !Numbers(c, b, 3)) return problems_.push_back("a bad beam: " + reply);
        // the beam is in the own team's frame: the right team's is turned half a circle
        const double sign = a.robot.side == simspark::Side::kLeft ? 1.0 : -1.0;
        a.robot.pos = {sign * b[0], sign * b[1]};
        a.robot.heading = b[2] * kDegToRad + (sign > 0 ? 0.0 : kPi);
      }
    }
  }

  FakeWorldOptions o_;
  std::vector<FakeEpisodeScript> scripts_;
  int agent_listen_ = -1, monitor_listen_ = -1, agent_port_ = 0, monitor_port_ = 0;
  int monitor_fd_ = -1;
  simspark::FrameDecoder monitor_in_;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::string left_team_;
  simspark::ServerPlayMode play_mode_ = simspark::ServerPlayMode::kBeforeKickOff;
  long long now_cycles_ = 0, game_cycles_ = 0, cycles_ = 0, no_syn_ = 0;
  Vec2 ball_, ball_vel_;
  bool show_placement_ = false, scripted_ = false, clock_stopped_ = false;
  FakeEpisodeSeen pending_;
  std::vector<FakeEpisodeSeen> episodes_;
  std::vector<std::string> commands_, problems_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ka::exp::testing
