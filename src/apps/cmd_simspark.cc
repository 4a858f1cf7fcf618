// `keepaway3d simspark replay|agent|track`: the real RoboCup 3D server.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "core/io.h"
#include "core/params.h"
#include "exp/calibrate.h"
#include "exp/simspark_keepaway.h"
#include "exp/simspark_live.h"
#include "exp/simspark_replay.h"
#include "exp/simspark_skills.h"
#include "exp/track_output.h"

namespace ka::apps {

namespace {

void PrintWarnings(const exp::SimsparkLiveResult& r) {
  for (const std::string& w : exp::LiveWarnings(r)) std::fprintf(stderr, "keepaway3d: %s\n", w.c_str());
  if (r.draw)
    std::fprintf(stderr, "keepaway3d: draw: %lld frames in %lld datagrams to RoboViz at %s, %lld dropped\n", r.draw->frames,
                 r.draw->datagrams, r.draw->peer.c_str(), r.draw->dropped);
}

void AddDrawOption(CLI::App* cmd, exp::LiveDrawOptions* d) {
  cmd->add_option("--draw", d->target,
                  "HOST[:PORT]: draw each agent's beliefs (balls per tracker, vision cone, pose) live in RoboViz "
                  "(UDP, port 32769 by default)");
}

void AddServerOptions(CLI::App* cmd, live::ServerOptions* s) {
  cmd->add_option("--host", s->host, "server host")->capture_default_str();
  cmd->add_option("--port", s->agent_port, "agent port")->capture_default_str()->check(CLI::Range(1, 65535));
  cmd->add_option("--monitor-port", s->monitor_port, "monitor port (0: none)")->capture_default_str()->check(CLI::Range(0, 65535));
  cmd->add_option("--team", s->team, "team name")->capture_default_str();
  cmd->add_flag("--sync", s->sync, "SimSpark's agent sync mode: every reply ends with (syn)");
  cmd->add_option("--record", s->record_dir, "write transcripts (the fixtures' format) into DIR");
  cmd->add_option("--timeout", s->timeout_s, "seconds of server silence that end the session with an error")
      ->capture_default_str()->check(CLI::Range(0.01, 3600.0));
}

Status AugmentSummary(const std::string& path, const nlohmann::json& extra) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return Status::Error("cannot read back " + path);
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return WriteFileAtomic(path, j.dump(2) + "\n");
}

void RegisterReplay(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand("replay", "decode a recorded agent session and run every tracker on it");
  static CommonOptions opts;
  static std::string transcript, monitor;
  static exp::EvaluationOptions eval;
  AddCommonOptions(cmd, &opts);
  cmd->add_option("TRANSCRIPT", transcript, "server -> agent messages, one per line")->required();
  cmd->add_option("--monitor", monitor, "the monitor stream of the same session, one message per line");
  cmd->add_option("--truth-offset", eval.truth_time_offset_s, "s added to the agent's game time to find the monitor frame")
      ->capture_default_str();
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    // read and check every input before writing anything
    exp::SimsparkReplayInput in;
    in.transcript_name = std::filesystem::path(transcript).filename().string();
    auto text = ReadFile(transcript);
    if (!text.ok()) {
      ctx.exit_code = BadInput(text.status());
      return;
    }
    in.transcript_text = std::move(text).value();
    if (!monitor.empty()) {
      auto m = ReadFile(monitor);
      if (!m.ok()) {
        ctx.exit_code = BadInput(m.status());
        return;
      }
      in.monitor_name = std::filesystem::path(monitor).filename().string();
      in.monitor_text = std::move(m).value();
    }
    auto r = exp::RunSimsparkReplay(all->config, in, eval);
    if (!r.ok()) {
      ctx.exit_code = BadInput(r.status());
      return;
    }
    const Status w = exp::WriteSimsparkReplay(*r, in, all->overrides, opts.out);
    if (!w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    std::printf("%s", exp::FormatSimsparkReplay(*r).c_str());
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

void RegisterAgent(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand("agent", "a live Nao on rcssserver3d: the soccer behaviour or standing, every tracker running");
  static CommonOptions opts;
  static exp::SimsparkAgentOptions ao;
  static std::vector<double> beam = {-3, 0, 0};
  static std::string behavior = "stand";
  AddCommonOptions(cmd, &opts);
  AddServerOptions(cmd, &ao.server);
  cmd->add_option("--behavior", behavior, "soccer (walk to the ball, kick at the goal, get up) or stand (head on the ball)")
      ->capture_default_str();
  cmd->add_option("--type", ao.robot_type, "robot type 0-4")->capture_default_str();
  cmd->add_option("--unum", ao.unum, "uniform number (0: the server chooses)")->capture_default_str()->check(CLI::Range(0, 11));
  cmd->add_option("--beam", beam, "x y rot: beam pose in the own team's frame (m, m, deg)")
      ->expected(3)->delimiter(',')->capture_default_str();
  cmd->add_option("--seconds", ao.seconds, "simulated seconds to run")->capture_default_str()->check(CLI::Range(0.02, 1e6));
  AddDrawOption(cmd, &ao.draw);
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    auto b = live::ParseBehavior(behavior);
    if (!b.ok()) {
      ctx.exit_code = BadInput(b.status());
      return;
    }
    if (*b == live::Behavior::kKeeper || *b == live::Behavior::kTaker) {
      ctx.exit_code = BadInput("--behavior " + behavior + " plays keepaway: use simspark keepaway");
      return;
    }
    ao.behavior = *b;
    ao.beam_x_m = beam[0];
    ao.beam_y_m = beam[1];
    ao.beam_rot_deg = beam[2];
    auto r = exp::RunSimsparkAgent(all->config, ao);
    if (!r.ok()) {
      ctx.exit_code = BadInput(r.status());
      return;
    }
    Status w = EnsureDirectory(opts.out);
    if (w.ok()) w = WriteFileAtomic(opts.out + "/summary.json", exp::SimsparkAgentSummary(*r, ao, all->overrides).dump(2) + "\n");
    if (!w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    const auto& c = r->agents[0]->counts();
    std::printf("%.2f s simulated in %.2f s: %lld messages, %lld See, %lld ball percepts, %lld hear\n", r->sim_seconds,
                r->wall_seconds, c.messages, c.see_messages, c.ball_percepts, c.hear_messages);
    if (r->tracking) std::printf("%s", exp::FormatTrackTable(*r->tracking).c_str());
    PrintWarnings(*r);
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

// `simspark track --scenario soccer`: the runs, their table, the outputs of `track`.
void RunLiveSoccer(const exp::Config& config, const std::vector<std::string>& overrides, const exp::SimsparkTrackOptions& to,
                   const CommonOptions& opts, Context& ctx, exp::SimsparkSoccerOptions so) {
  so.server = to.server;
  so.seed = to.seed;
  so.draw = to.draw;
  std::vector<exp::SimsparkSoccerRun> runs;
  auto r = exp::RunSimsparkSoccer(config, so, &runs);
  if (!r.ok()) {
    ctx.exit_code = BadInput(r.status());
    return;
  }
  Status w = exp::WriteTrackOutputs(*r->tracking, overrides, opts.out, "");
  nlohmann::json extra = exp::LiveSessionJson(*r);
  extra["command"] = "simspark track";
  extra["scenario"] = "soccer";
  extra["server"] = {{"host", to.server.host}, {"agent_port", to.server.agent_port},
                     {"monitor_port", to.server.monitor_port}, {"sync", to.server.sync}};
  extra["robot_type"] = so.robot_type;
  nlohmann::json rj = nlohmann::json::array();
  long long goals = 0;
  for (const auto& run : runs) {
    goals += run.goal ? 1 : 0;
    rj.push_back({{"goal", run.goal}, {"seconds", run.seconds}, {"kicks", run.kicks}, {"falls", run.falls}, {"get_ups", run.get_ups}, {"get_ups_back", run.get_ups_back}, {"falls_back", run.falls_back}});
  }
  extra["soccer_runs"] = rj;
  extra["goals"] = goals;
  extra["frame"] = "global, estimates placed with the agent's own pose belief (self-localisation), as the embedded soccer scenario";
  if (w.ok()) w = AugmentSummary(opts.out + "/summary.json", extra);
  if (!w.ok()) {
    ctx.exit_code = BadInput(w);
    return;
  }
  std::printf("%lld goals in %zu runs\n", goals, runs.size());
  std::printf("%s", exp::FormatTrackTable(*r->tracking).c_str());
  PrintWarnings(*r);
  std::printf("outputs in %s\n", opts.out.c_str());
}

void RegisterLiveTrack(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand(
      "track", "Table I on the real server: standing Naos with balls rolled by the trainer, or the soccer behaviour until a goal");
  static CommonOptions opts;
  static exp::SimsparkTrackOptions to;
  static exp::SimsparkSoccerOptions so;
  static double seconds = 0;
  static std::string scenario = "standing";
  AddCommonOptions(cmd, &opts);
  AddServerOptions(cmd, &to.server);
  cmd->add_option("--scenario", scenario, "standing (balls rolled past standing robots) or soccer (play until a goal)")
      ->capture_default_str();
  cmd->add_option("--runs", so.runs, "soccer: runs, each until a goal or soccer.max_time_s")->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_option("--type", so.robot_type, "soccer: robot type 0-4")->capture_default_str();
  cmd->add_flag("--trace", so.trace, "soccer: one line a cycle on stderr (the command, the motion, the monitor's torso, head and ball, the belief, the odometry, the believed camera, the neck; scripts/trace-stats.py reads it)");
  cmd->add_option("--agents", to.agents, "standing agents")->capture_default_str()->check(CLI::Range(1, 11));
  cmd->add_option("--seed", to.seed, "seed of the ball positions, directions and speeds")->capture_default_str();
  cmd->add_option("--seconds", seconds, "game seconds to run (default: standing.duration_s)")->check(CLI::Range(0.1, 1e6));
  AddDrawOption(cmd, &to.draw);
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    exp::Config config = all->config;
    if (scenario == "soccer") {
      RunLiveSoccer(config, all->overrides, to, opts, ctx, so);
      return;
    }
    if (scenario != "standing") {
      ctx.exit_code = BadInput(Status::Error("unknown scenario '" + scenario + "' (standing or soccer)"));
      return;
    }
    if (seconds > 0) config.standing.duration_s = seconds;
    auto r = exp::RunSimsparkTrack(config, to);
    if (!r.ok()) {
      ctx.exit_code = BadInput(r.status());
      return;
    }
    Status w = exp::WriteTrackOutputs(*r->tracking, all->overrides, opts.out, "");
    nlohmann::json extra = exp::LiveSessionJson(*r);
    extra["command"] = "simspark track";
    extra["server"] = {{"host", to.server.host}, {"agent_port", to.server.agent_port},
                       {"monitor_port", to.server.monitor_port}, {"sync", to.server.sync}};
    extra["agent_count"] = to.agents;
    extra["balls_rolled"] = r->balls_rolled;
    extra["excluded_after_placement_s"] = config.standing.exclude_after_placement_s;
    extra["frame"] = "global, estimates placed with the robots' true poses from the monitor";
    if (w.ok()) w = AugmentSummary(opts.out + "/summary.json", extra);
    if (!w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    std::printf("%s", exp::FormatTrackTable(*r->tracking).c_str());
    PrintWarnings(*r);
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

void RegisterWalk(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand("walk", "one Nao walking at a fixed or random commands, every joint driven; the monitor's truth");
  static CommonOptions opts;
  static exp::SimsparkWalkOptions wo;
  AddCommonOptions(cmd, &opts);
  AddServerOptions(cmd, &wo.server);
  cmd->add_option("--vx", wo.vx_mps, "forward speed asked (m/s)")->capture_default_str();
  cmd->add_option("--vy", wo.vy_mps, "sideways speed asked, to the left (m/s)")->capture_default_str();
  cmd->add_option("--omega", wo.omega_rps, "turn rate asked, counter-clockwise (rad/s)")->capture_default_str();
  cmd->add_option("--seconds", wo.seconds, "simulated seconds of walking")->capture_default_str()->check(CLI::Range(0.02, 1e5));
  cmd->add_option("--stand", wo.stand_s, "simulated seconds standing before")->capture_default_str()->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--type", wo.robot_type, "robot type 0-4")->capture_default_str();
  cmd->add_option("--random", wo.random_s, "walk this many seconds under random commands instead (0: the fixed command)")
      ->capture_default_str()->check(CLI::Range(0.0, 1e5));
  cmd->add_option("--seed", wo.seed, "seed of the random commands")->capture_default_str();
  cmd->add_option("--hold-min", wo.hold_min_s, "shortest time a random command is held (s)")->capture_default_str();
  cmd->add_option("--hold-max", wo.hold_max_s, "longest time a random command is held (s)")->capture_default_str();
  cmd->add_flag("--no-feedback", wo.no_feedback, "walk without the gyro (open loop)");
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    auto r = exp::RunSimsparkWalk(all->config, wo);
    if (!r.ok()) {
      ctx.exit_code = BadInput(r.status());
      return;
    }
    nlohmann::json j = exp::RunMetadata("simspark walk", wo.seed, all->overrides);
    if (wo.random_s <= 0) j.erase("seed");
    j["command_mps"] = {{"vx", wo.vx_mps}, {"vy", wo.vy_mps}, {"omega_rps", wo.omega_rps}};
    j["random_s"] = wo.random_s;
    j["feedback"] = !wo.no_feedback;
    j["robot_type"] = wo.robot_type;
    j["seconds"] = r->walk_seconds;
    j["truth"] = {{"dx_m", r->true_dx_m}, {"dy_m", r->true_dy_m}, {"dtheta_rad", r->true_dtheta_rad},
                  {"vx_mps", r->mean_vx_mps}, {"vy_mps", r->mean_vy_mps}, {"omega_rps", r->mean_omega_rps},
                  {"speed_mps", r->mean_speed_mps}, {"turn_rps", r->mean_turn_rps}, {"min_torso_z_m", r->min_torso_z_m}};
    j["asked"] = {{"speed_mps", r->asked_speed_mps}, {"turn_rps", r->asked_turn_rps}};
    j["odometry"] = {{"dx_m", r->odometry_x_m}, {"dy_m", r->odometry_y_m}, {"dtheta_rad", r->odometry_theta_rad},
                     {"segment_error_m", r->odometry_error_m}, {"error_per_m", r->odometry_error_per_m},
                     {"segment_yaw_error_rad", r->odometry_yaw_error_rad}};
    const double minutes = r->walk_seconds / 60.0;
    j["falls"] = r->falls;
    j["falls_per_minute"] = exp::OrNull(minutes > 0, r->falls / minutes);
    j["replacements"] = r->replacements;
    j["falls_accelerometer"] = r->accelerometer_falls;
    j["ik_failures"] = r->ik_failures;
    j["wall_seconds"] = r->wall_seconds;
    nlohmann::json segs = nlohmann::json::array();
    for (const exp::WalkSegment& s : r->segments)
      segs.push_back({{"command", {s.command.vx_mps, s.command.vy_mps, s.command.omega_rps}},
                      {"seconds", s.seconds},
                      {"truth", {s.truth.p.x, s.truth.p.y, s.truth.theta}},
                      {"odometry", {s.odometry.p.x, s.odometry.p.y, s.odometry.theta}}});
    j["segments"] = segs;
    Status w = EnsureDirectory(opts.out);
    if (w.ok()) w = WriteFileAtomic(opts.out + "/summary.json", j.dump(2) + "\n");
    if (!w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    std::printf("walked %.2f s: true %.3f / %.3f m, %.3f rad (odometry %.3f / %.3f m, %.3f rad); %lld falls; lowest torso %.3f m\n",
                r->walk_seconds, r->true_dx_m, r->true_dy_m, r->true_dtheta_rad, r->odometry_x_m, r->odometry_y_m,
                r->odometry_theta_rad, r->falls, r->min_torso_z_m);
    if (wo.random_s > 0)
      std::printf("random commands: %zu segments, %.2f falls/min; mean true speed %.3f m/s, |turn| %.3f rad/s "
                  "(asked %.3f m/s, %.3f rad/s); odometry error %.3f m per segment (%.1f %% of the path), %.3f rad\n",
                  r->segments.size(), minutes > 0 ? r->falls / minutes : 0.0, r->mean_speed_mps, r->mean_turn_rps,
                  r->asked_speed_mps, r->asked_turn_rps, r->odometry_error_m, 100 * r->odometry_error_per_m,
                  r->odometry_yaw_error_rad);
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

// A --motion file of key frames, read before the server is touched.
Status ReadMotionFile(const std::string& path, std::optional<motion::KeyframeMotion>* out) {
  if (path.empty()) return Status::Ok();
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  auto m = exp::KeyframeMotionFromJson(*text);
  if (!m.ok()) return Status::Error(path + ": " + m.status().message());
  *out = std::move(m).value();
  return Status::Ok();
}

Status WriteSummary(const std::string& dir, const nlohmann::json& j) {
  Status w = EnsureDirectory(dir);
  if (w.ok()) w = WriteFileAtomic(dir + "/summary.json", j.dump(2) + "\n");
  return w;
}

void RegisterGetUp(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand("getup", "honest falls (a leaning pose) and the get-up, timed by the monitor's truth");
  static CommonOptions opts;
  static exp::GetUpProbeOptions go;
  static std::string from = "front", motion_file;
  AddCommonOptions(cmd, &opts);
  AddServerOptions(cmd, &go.server);
  cmd->add_option("--from", from, "the side it falls to and gets up from: front or back")->capture_default_str();
  cmd->add_option("--trials", go.trials, "falls")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->add_option("--type", go.robot_type, "robot type 0-4")->capture_default_str();
  cmd->add_option("--trial-timeout", go.timeout_s, "seconds after a fall without standing: a failed trial")->capture_default_str()
      ->check(CLI::Range(1.0, 600.0));
  cmd->add_option("--motion", motion_file, "key frames (JSON) to run instead of the built-in get-up");
  cmd->add_flag("--trace", go.trace, "one line a cycle on stderr: phase, the monitor's torso height, ACC");
  cmd->add_option("--push-jitter", go.push_jitter_deg, "deg: each push's hip and ankle pitch drawn within +-this (0: alike)")
      ->capture_default_str();
  cmd->add_option("--seed", go.seed, "seed of the push jitter")->capture_default_str();
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    if (from != "front" && from != "back") {
      ctx.exit_code = BadInput("--from must be front or back, not '" + from + "'");
      return;
    }
    go.from = from == "front" ? motion::GetUpFrom::kFront : motion::GetUpFrom::kBack;
    if (auto m = motion::NaoModel::ForType(go.robot_type); !m.ok()) {
      ctx.exit_code = BadInput(m.status());
      return;
    }
    if (Status s = ReadMotionFile(motion_file, &go.motion); !s.ok()) {
      ctx.exit_code = BadInput(s);
      return;
    }
    auto r = exp::RunGetUpProbe(all->config, go);
    if (!r.ok()) {
      ctx.exit_code = BadInput(r.status());
      return;
    }
    nlohmann::json j = exp::RunMetadata("simspark getup", 0, all->overrides);
    j.erase("seed");
    j.update(exp::GetUpProbeJson(*r, go));
    if (Status w = WriteSummary(opts.out, j); !w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    std::printf("%s", exp::FormatGetUpProbe(*r).c_str());
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

void RegisterKick(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand("kick", "the kick from a stand, the ball put in the kick zone; distance and direction from the monitor");
  static CommonOptions opts;
  static exp::KickProbeOptions ko;
  static std::string foot = "right", motion_file;
  static std::vector<double> offset = {0, 0};
  AddCommonOptions(cmd, &opts);
  AddServerOptions(cmd, &ko.server);
  cmd->add_option("--trials", ko.trials, "kicks")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->add_option("--type", ko.robot_type, "robot type 0-4")->capture_default_str();
  cmd->add_option("--foot", foot, "kicking foot: left or right")->capture_default_str();
  cmd->add_option("--offset", offset, "dx,dy: the ball off the kick zone's centre, torso frame (m)")
      ->expected(2)->delimiter(',')->capture_default_str();
  cmd->add_option("--motion", motion_file, "key frames (JSON) to run instead of the built-in kick");
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    if (foot != "left" && foot != "right") {
      ctx.exit_code = BadInput("--foot must be left or right, not '" + foot + "'");
      return;
    }
    ko.foot = foot == "left" ? motion::Side::kLeft : motion::Side::kRight;
    ko.offset_x_m = offset[0];
    ko.offset_y_m = offset[1];
    if (auto m = motion::NaoModel::ForType(ko.robot_type); !m.ok()) {
      ctx.exit_code = BadInput(m.status());
      return;
    }
    if (Status s = ReadMotionFile(motion_file, &ko.motion); !s.ok()) {
      ctx.exit_code = BadInput(s);
      return;
    }
    auto r = exp::RunKickProbe(all->config, ko);
    if (!r.ok()) {
      ctx.exit_code = BadInput(r.status());
      return;
    }
    nlohmann::json j = exp::RunMetadata("simspark kick", 0, all->overrides);
    j.erase("seed");
    j.update(exp::KickProbeJson(*r, ko));
    const motion::KickZone zone = motion::ZoneFor(ko.foot, all->config.kick);
    j["kick_zone_m"] = {{"x", zone.x_m}, {"y", zone.y_m}, {"half_x", zone.half_x_m}, {"half_y", zone.half_y_m}};
    if (Status w = WriteSummary(opts.out, j); !w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    std::printf("%s", exp::FormatKickProbe(*r).c_str());
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

void RegisterCalibrate(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand(
      "calibrate", "the embedded robot's parameters measured on the real server: walk, sway, IMU, kick, contact, get-up");
  static CommonOptions opts;
  static exp::CalibrateOptions co;
  AddCommonOptions(cmd, &opts);
  AddServerOptions(cmd, &co.server);
  cmd->add_option("--robot-type", co.robot_type, "robot type 0-4")->capture_default_str();
  cmd->add_option("--trials", co.trials, "trials per walk direction and contact setup (kicks 10x and 81 on a grid, falls 5x per side)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", co.seed, "seed of the kicks' ball places")->capture_default_str();
  cmd->add_option("--parts", co.parts, "parts to run: walk, kick, contact, getup")->delimiter(',')->capture_default_str();
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    if (auto m = motion::NaoModel::ForType(co.robot_type); !m.ok()) {
      ctx.exit_code = BadInput(m.status());
      return;
    }
    for (const std::string& p : co.parts) {
      const auto& all_parts = exp::CalibrationParts();
      if (std::find(all_parts.begin(), all_parts.end(), p) == all_parts.end()) {
        ctx.exit_code = BadInput("--parts: unknown part '" + p + "' (walk, kick, contact, getup)");
        return;
      }
    }
    if (co.server.monitor_port == 0) {
      ctx.exit_code = BadInput("calibrate needs the monitor port for the truth");
      return;
    }
    const exp::CalibrationResult r = exp::RunCalibration(all->config, co);
    const auto est = exp::EstimateRobot(r, all->config.sim.robot);
    nlohmann::json meta = exp::RunMetadata("simspark calibrate", co.seed, all->overrides);
    if (Status w = exp::WriteCalibration(opts.out, r, est, co, meta); !w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    for (const exp::Estimate& e : est)
      std::printf("%-34s %10.4g  (sd %.3g, n %lld; was %.4g)%s\n", e.key.c_str(), e.value, e.spread, e.n, e.previous,
                  e.adopt ? "" : "  not adopted");
    std::printf("%.0f simulated s in %.0f wall s\noutputs in %s\n", r.sim_seconds, r.wall_seconds, opts.out.c_str());
    if (!r.failed.empty()) ctx.exit_code = BadInput("calibrate stopped in " + r.failed + " (what was measured is in " + opts.out + ")");
  });
}

}  // namespace

// `simspark keepaway`: Table II on the real server, resumable in its --out folder.
void RegisterKeepaway(CLI::App* parent, Context& ctx) {
  auto* cmd = parent->add_subcommand("keepaway", "Table II on the real server: 3 keepers and 1 taker, each a live Nao, "
                                                  "placed and judged by the trainer from the monitor");
  static CommonOptions opts;
  static exp::SimsparkKeepawayOptions ko;
  static std::vector<std::string> policy_files;
  static bool no_embedded = false;
  AddCommonOptions(cmd, &opts);
  AddServerOptions(cmd, &ko.server);
  cmd->add_option("--episodes", ko.episodes, "episodes per behaviour and tracker")->capture_default_str();
  cmd->add_option("--seed", ko.seed, "root random seed (the episode starts of `baselines` with the same seed)")->capture_default_str();
  cmd->add_option("--behaviors", ko.behaviors, "random, always-hold, hand-coded, learned (with --policy)")
      ->delimiter(',')->capture_default_str();
  cmd->add_option("--trackers", ko.trackers, "the keepers' ball trackers")->delimiter(',')->capture_default_str();
  cmd->add_option("--policy", policy_files, "a policy saved by `learn` (one for every keeper, or one each), played greedily "
                                            "as the behaviour 'learned'");
  cmd->add_option("--type", ko.robot_type, "robot type 0-4")->capture_default_str();
  cmd->add_option("--taker-team", ko.taker_team, "the takers' team name")->capture_default_str();
  cmd->add_flag("--no-embedded", no_embedded, "do not run the embedded simulator's same cells beside it");
  cmd->callback([&ctx] {
    auto all = LoadConfig(opts);
    if (!all.ok()) {
      ctx.exit_code = BadInput(all.status());
      return;
    }
    const exp::Config& config = all->config;
    auto policies = exp::LoadKeeperPolicies(policy_files, config.keepaway.keepers, config.keepaway.takers);
    if (!policies.ok()) {
      ctx.exit_code = BadInput(policies.status());
      return;
    }
    exp::SimsparkKeepawayOptions o = ko;
    if (!policy_files.empty() && std::find(o.behaviors.begin(), o.behaviors.end(), "learned") == o.behaviors.end())
      o.behaviors.push_back("learned");
    o.progress_path = opts.out + "/progress.jsonl";
    auto r = exp::RunSimsparkKeepaway(config, o, *policies, [](const exp::LiveEpisode& e, int done, int total) {
      std::fprintf(stderr, "keepaway3d: episode %d/%d: %s %s episode %d: %.2f s, %s\n", done, total, e.behavior.c_str(),
                   e.tracker.c_str(), e.outcome.episode, e.outcome.duration_s, std::string(keepaway::EndReasonName(e.outcome.reason)).c_str());
    });
    if (!r.ok()) {
      ctx.exit_code = BadInput(r.status());
      return;
    }
    // the embedded simulator's same cells (the baselines only: `learn --eval` plays a policy there)
    std::optional<exp::BaselinesResult> embedded;
    if (!no_embedded) {
      exp::BaselinesOptions bo;
      bo.episodes = o.episodes;
      bo.seed = o.seed;
      bo.behaviors.clear();
      for (const auto& b : o.behaviors)
        if (b != "learned") bo.behaviors.push_back(b);
      bo.trackers = o.trackers;
      bo.taker_tracker = o.taker_tracker;
      if (!bo.behaviors.empty()) {
        auto e = exp::RunBaselines(config, bo);
        if (!e.ok()) {
          ctx.exit_code = BadInput(e.status());
          return;
        }
        embedded = std::move(e).value();
        if (Status w = exp::WriteBaselinesOutputs(*embedded, all->overrides, opts.out + "/embedded"); !w.ok()) {
          ctx.exit_code = BadInput(w);
          return;
        }
      }
    }
    if (Status w = exp::WriteSimsparkKeepawayOutputs(*r, o, embedded ? &*embedded : nullptr, all->overrides, opts.out); !w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    std::printf("%s", exp::FormatSimsparkKeepawayTable(*r, embedded ? &*embedded : nullptr).c_str());
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

void RegisterSimspark(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("simspark", "the real RoboCup 3D server (rcssserver3d): replay, agent, track");
  cmd->require_subcommand(1);
  RegisterReplay(cmd, ctx);
  RegisterAgent(cmd, ctx);
  RegisterLiveTrack(cmd, ctx);
  RegisterKeepaway(cmd, ctx);
  RegisterWalk(cmd, ctx);
  RegisterGetUp(cmd, ctx);
  RegisterKick(cmd, ctx);
  RegisterCalibrate(cmd, ctx);
}

}  // namespace ka::apps
