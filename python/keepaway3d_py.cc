// The `_keepaway3d` extension: the keepaway and soccer environments (env/), the ball
// trackers (track/) and the experiments (exp/) for Python. The Python
// package keepaway3d wraps it in Gymnasium's and PettingZoo's shapes.
//
// Bad input raises ValueError with the library's one-line message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/world_model.h"
#include "env/keepaway_env.h"
#include "env/soccer_env.h"
#include "exp/baselines.h"
#include "exp/config.h"
#include "exp/keepaway_episode.h"
#include "exp/learn.h"
#include "exp/track_experiment.h"
#include "exp/track_output.h"
#include "keepaway/policy.h"
#include "track/comm_fallback.h"
#include "track/factory.h"

namespace py = pybind11;

namespace ka::py_bindings {
namespace {

[[noreturn]] void Raise(const Status& s) { throw py::value_error(s.message()); }
void Check(const Status& s) {
  if (!s.ok()) Raise(s);
}
template <typename T>
T Take(Result<T> r) {
  if (!r.ok()) Raise(r.status());
  return std::move(r).value();
}
// Runs a command without the GIL (it may run threads of its own for long),
// then takes its result with the GIL held again.
template <typename F>
auto TakeWithoutGil(F&& run) {
  std::optional<decltype(run())> r;
  {
    py::gil_scoped_release release;
    r.emplace(run());
  }
  return Take(std::move(*r));
}

// A configuration: the defaults, then a TOML file (may be empty), then each "key=value".
exp::Config MakeConfig(const std::string& config_file, const std::vector<std::string>& sets) {
  exp::Config c;
  Take(exp::ApplyOverrides(c, config_file, sets));
  Check(c.Validate());
  return c;
}

py::object JsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::array_t<float> StateArray(const std::vector<double>& v) {
  py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
  float* p = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) p[i] = static_cast<float>(v[i]);
  return a;
}

py::dict OutcomeDict(const env::KeepawayEpisodeOutcome& o) {
  py::dict d;
  d["episode"] = o.episode;
  d["start_s"] = o.start_s;
  d["end_s"] = o.end_s;
  d["duration_s"] = o.duration_s;
  d["reason"] = std::string(keepaway::EndReasonName(o.reason));
  d["cycles"] = o.cycles;
  d["decisions"] = o.decisions;
  d["hold_decisions"] = o.hold_decisions;
  d["pass_decisions"] = o.pass_decisions;
  d["kicks"] = o.kicks;
  d["kick_misses"] = o.kick_misses;
  d["falls"] = o.falls;
  d["keeper_ball_error_m"] = o.keeper_ball_error_m;
  d["keeper_ball_unseen"] = o.keeper_ball_unseen;
  d["passes"] = static_cast<long long>(o.passes.size());
  return d;
}

// One cycle of a soccer episode as a dict (python/keepaway3d/envs.py's SoccerEnv.step).
py::dict SoccerCycleDict(const env::SoccerEpisode& e) {
  const sim::Percepts& p = e.percepts();
  const agent::WorldModel& wm = e.world_model();
  py::dict d;
  d["cycle"] = p.cycle;
  d["time_s"] = p.time_s;
  d["has_vision"] = p.has_vision;
  // the camera's ball, as the trackers were given it (torso frame)
  const auto& z = wm.measurement();
  d["seen"] = z && !z->from_teammate ? py::object(py::make_tuple(z->pos_m.x, z->pos_m.y)) : py::object(py::none());
  d["odometry"] = py::make_tuple(p.odometry.dx_m, p.odometry.dy_m, p.odometry.dtheta_rad);
  const Vec3 b = e.true_ball();
  const Pose2& t = e.true_pose();
  const Pose2& self = wm.self();
  d["ball"] = py::make_tuple(b.x, b.y, b.z);
  d["pose"] = py::make_tuple(t.p.x, t.p.y, t.theta);
  d["self"] = py::make_tuple(self.p.x, self.p.y, self.theta);
  d["in_view"] = e.in_view();
  d["scored"] = e.scored();
  // every tracker's estimate in the field frame (through the self-localization), None without one
  py::dict est;
  const auto& names = e.game().trackers();
  for (int k = 0; k < wm.num_trackers(); ++k) {
    const Vec2 g = wm.ball_global(k);
    est[py::str(names[static_cast<std::size_t>(k)])] =
        wm.tracker(k).Estimate().valid ? py::object(py::make_tuple(g.x, g.y)) : py::object(py::none());
  }
  d["estimates"] = est;
  d["done"] = e.done();
  d["end"] = std::string(env::SoccerEndName(e.end()));
  return d;
}

// One tracker as the world model drives it: odometry every cycle, then a measurement when there is one.
class PyTracker {
 public:
  PyTracker(const std::string& name, const exp::Config& c) : c_(c), t_(Take(track::MakeTracker(name, c.track))) {}
  std::string name() const { return std::string(t_->name()); }
  // odometry: (dx_m, dy_m, dtheta_rad) of the torso over one cycle, in the previous torso frame
  void Predict(std::tuple<double, double, double> odo) {
    odo_ = {std::get<0>(odo), std::get<1>(odo), std::get<2>(odo)};
    t_->Predict({odo_.dx_m, odo_.dy_m, odo_.dtheta_rad}, c_.sim.timing.cycle_s);
  }
  // a camera's ball position in the torso frame (the perception's noise model, as the world model builds it)
  void Update(std::tuple<double, double> z) {
    t_->Update(agent::MakeBallMeasurement({std::get<0>(z), std::get<1>(z)}, odo_, c_.perception, c_.sim.timing.cycle_s));
  }
  // a teammate's ball (field frame, its age), seen from `self` (x, y, theta)
  void UpdateHeard(std::tuple<double, double> pos, std::tuple<double, double> vel, double age_s,
                   std::tuple<double, double, double> self) {
    track::CommBall b;
    b.valid = true;
    b.pos_m = {std::get<0>(pos), std::get<1>(pos)};
    b.vel_mps = {std::get<0>(vel), std::get<1>(vel)};
    const Pose2 s{{std::get<0>(self), std::get<1>(self)}, std::get<2>(self)};
    t_->Update(track::HeardToMeasurement(b, age_s, s, c_.sim.ball.rolling_decay_per_s, c_.track.comm.heard_sigma_m));
  }
  void Reset() { t_->Reset(); }
  py::object Estimate() const {
    const track::BallEstimate e = t_->Estimate();
    if (!e.valid) return py::none();
    py::dict d;
    d["pos"] = py::make_tuple(e.pos_m.x, e.pos_m.y);
    d["vel"] = py::make_tuple(e.vel_mps.x, e.vel_mps.y);
    d["var_x"] = e.var_x;
    d["var_y"] = e.var_y;
    d["cov_xy"] = e.cov_xy;
    return d;
  }
  // The estimate in the field frame of `self` (x, y, theta), as the log's est_* columns; None before the first measurement.
  py::object EstimateGlobal(std::tuple<double, double, double> self) const {
    const track::BallEstimate e = t_->Estimate();
    if (!e.valid) return py::none();
    const Frame2 f(Pose2{{std::get<0>(self), std::get<1>(self)}, std::get<2>(self)});
    const Vec2 g = f.ToGlobal(e.pos_m);
    return py::make_tuple(g.x, g.y);
  }

 private:
  exp::Config c_;
  std::unique_ptr<track::BallTracker> t_;
  sim::Odometry odo_;
};

}  // namespace
}  // namespace ka::py_bindings

PYBIND11_MODULE(_keepaway3d, m) {
  using namespace ka;
  using namespace ka::py_bindings;
  m.doc() = "keepaway3d's C++ core: the keepaway and soccer environments, the ball trackers and the experiments";

  py::class_<env::KeepawayGame>(m, "Game")
      .def(py::init([](std::uint64_t seed, const std::string& tracker, const std::string& taker_tracker,
                       const std::vector<std::string>& sets, const std::string& config_file) {
             const exp::Config c = MakeConfig(config_file, sets);
             return Take(env::KeepawayGame::Create(exp::MakeKeepawaySetup(c), seed, tracker, taker_tracker));
           }),
           py::arg("seed") = 1, py::arg("tracker") = "ekf", py::arg("taker_tracker") = "ekf",
           py::arg("sets") = std::vector<std::string>{}, py::arg("config_file") = "")
      .def_property_readonly("keepers", &env::KeepawayGame::keepers)
      .def_property_readonly("takers", &env::KeepawayGame::takers)
      .def_property_readonly("num_actions", &env::KeepawayGame::num_actions)
      .def_property_readonly("num_state_vars", &env::KeepawayGame::num_state_vars)
      .def_property_readonly("seed", &env::KeepawayGame::seed)
      .def_property_readonly("tracker", &env::KeepawayGame::tracker)
      .def_property_readonly("max_episode_s", [](const env::KeepawayGame& g) { return g.setup().keepaway.max_episode_s; });

  // The pending decision in one crossing of the binding (the AEC env's step reads it all):
  // (keeper, reward_s, observation, time_s, first), None once the episode has ended.
  auto decision_tuple = [](const env::KeepawayEpisode& e) -> py::object {
    if (e.done()) return py::none();
    const auto& d = e.decision();
    return py::make_tuple(d.keeper, d.reward_s, StateArray(d.state), d.time_s, d.first);
  };

  py::class_<env::KeepawayEpisode>(m, "Episode")
      .def(py::init([](const env::KeepawayGame& g, int episode) { return Take(env::KeepawayEpisode::Create(g, episode)); }),
           py::arg("game"), py::arg("episode") = 0)
      .def_property_readonly("done", &env::KeepawayEpisode::done)
      .def_property_readonly("keeper", [](const env::KeepawayEpisode& e) { return e.done() ? -1 : e.decision().keeper; })
      .def_property_readonly("decision_time_s", [](const env::KeepawayEpisode& e) { return e.decision().time_s; })
      .def_property_readonly("reward_s", [](const env::KeepawayEpisode& e) { return e.decision().reward_s; })
      .def_property_readonly("first", [](const env::KeepawayEpisode& e) { return e.decision().first; })
      .def_property_readonly("time_s", &env::KeepawayEpisode::time_s)
      .def_property_readonly("episode", &env::KeepawayEpisode::episode)
      .def("observation", [](const env::KeepawayEpisode& e) { return StateArray(e.decision().state); },
           "the deciding keeper's state variables, float32")
      .def("act",
           [](env::KeepawayEpisode& e, int a) { Check(e.Act(a)); },
           py::arg("action"), "takes the pending decision's action and plays on to the next decision or the end")
      .def("pending", decision_tuple,
           "the pending decision as (keeper, reward_s, observation, time_s, first); None at the end")
      .def(
          "decide",
          [decision_tuple](env::KeepawayEpisode& e, int a) {
            Check(e.Act(a));
            return decision_tuple(e);
          },
          py::arg("action"), "act(action), then pending(): one crossing for both")
      .def("hold_to_end",
           [](env::KeepawayEpisode& e) {
             while (!e.done()) Check(e.Act(0));
           },
           "holds at every decision until the end, all in C++ (the benchmark's reference)")
      .def_property_readonly("terminal_reward_s", &env::KeepawayEpisode::terminal_reward_s)
      .def_property_readonly("decided", &env::KeepawayEpisode::decided)
      .def("outcome", [](const env::KeepawayEpisode& e) { return OutcomeDict(e.outcome()); })
      .def("copy", [](const env::KeepawayEpisode& e) { return env::KeepawayEpisode(e); })
      .def("__copy__", [](const env::KeepawayEpisode& e) { return env::KeepawayEpisode(e); })
      .def("__deepcopy__", [](const env::KeepawayEpisode& e, py::dict) { return env::KeepawayEpisode(e); });

  py::class_<env::SoccerGame>(m, "SoccerGame")
      .def(py::init([](const std::string& scenario, std::uint64_t seed, const std::string& control,
                       const std::vector<std::string>& sets) {
             const exp::Config c = MakeConfig("", sets);
             return Take(env::SoccerGame::Create(exp::MakeSoccerSetup(c), Take(env::ParseSoccerScenario(scenario)), seed,
                                                 control));
           }),
           py::arg("scenario") = "soccer", py::arg("seed") = 1, py::arg("control") = "ekf",
           py::arg("sets") = std::vector<std::string>{})
      .def_property_readonly("scenario", [](const env::SoccerGame& g) { return std::string(env::SoccerScenarioName(g.scenario())); })
      .def_property_readonly("seed", &env::SoccerGame::seed)
      .def_property_readonly("trackers", &env::SoccerGame::trackers)
      .def_property_readonly("control", [](const env::SoccerGame& g) { return g.trackers()[static_cast<std::size_t>(g.control())]; })
      .def_property_readonly("max_time_s", &env::SoccerGame::max_time_s)
      .def_property_readonly("cycle_s", [](const env::SoccerGame& g) { return g.setup().sim.timing.cycle_s; });

  py::class_<env::SoccerEpisode>(m, "SoccerEpisode")
      .def(py::init([](const env::SoccerGame& g, int run) { return Take(env::SoccerEpisode::Create(g, run)); }),
           py::arg("game"), py::arg("run") = 0)
      .def("step",
           [](env::SoccerEpisode& e) {
             Check(e.Step());
             return SoccerCycleDict(e);
           },
           "plays one cycle; what it was (a step after the end raises ValueError)")
      .def_property_readonly("done", &env::SoccerEpisode::done)
      .def_property_readonly("end", [](const env::SoccerEpisode& e) { return std::string(env::SoccerEndName(e.end())); })
      .def_property_readonly("run", &env::SoccerEpisode::run)
      .def_property_readonly("cycles", &env::SoccerEpisode::cycles)
      .def_property_readonly("time_s", &env::SoccerEpisode::time_s)
      .def("copy", [](const env::SoccerEpisode& e) { return env::SoccerEpisode(e); })
      .def("__copy__", [](const env::SoccerEpisode& e) { return env::SoccerEpisode(e); })
      .def("__deepcopy__", [](const env::SoccerEpisode& e, py::dict) { return env::SoccerEpisode(e); });

  // exp's RunKeepawayEpisode with a baseline behaviour for every keeper: the reference a Python loop is checked against
  m.def(
      "run_episode",
      [](const std::string& behavior, int episode, std::uint64_t seed, const std::string& tracker,
         const std::string& taker_tracker, const std::vector<std::string>& sets) {
        const exp::Config c = MakeConfig("", sets);
        std::vector<std::unique_ptr<keepaway::KeeperPolicy>> owned;
        std::vector<keepaway::KeeperPolicy*> ptrs;
        for (int k = 0; k < c.keepaway.keepers; ++k) {
          owned.push_back(Take(keepaway::MakeBaselinePolicy(behavior, c.keepaway.keepers, c.keepaway.takers)));
          ptrs.push_back(owned.back().get());
        }
        struct Times final : keepaway::EpisodeObserver {
          py::list times, keepers, rewards;
          void OnDecision(const keepaway::DecisionRecord& d) override {
            times.append(d.time_s);
            keepers.append(d.keeper);
            rewards.append(d.reward_s);
          }
        } obs;
        const auto o = Take(exp::RunKeepawayEpisode(c, {episode, seed, tracker, taker_tracker}, ptrs, &obs));
        py::dict d = OutcomeDict(o);
        d["decision_times_s"] = obs.times;
        d["decision_keepers"] = obs.keepers;
        d["decision_rewards_s"] = obs.rewards;
        return d;
      },
      py::arg("behavior") = "always-hold", py::arg("episode") = 0, py::arg("seed") = 1, py::arg("tracker") = "ekf",
      py::arg("taker_tracker") = "ekf", py::arg("sets") = std::vector<std::string>{});

  py::class_<PyTracker>(m, "Tracker")
      .def(py::init([](const std::string& name, const std::vector<std::string>& sets) {
             return PyTracker(name, MakeConfig("", sets));
           }),
           py::arg("name"), py::arg("sets") = std::vector<std::string>{})
      .def_property_readonly("name", &PyTracker::name)
      .def("predict", &PyTracker::Predict, py::arg("odometry"))
      .def("update", &PyTracker::Update, py::arg("measurement"))
      .def("update_heard", &PyTracker::UpdateHeard, py::arg("pos"), py::arg("vel"), py::arg("age_s"), py::arg("self_pose"))
      .def("reset", &PyTracker::Reset)
      .def("estimate", &PyTracker::Estimate)
      .def("estimate_global", &PyTracker::EstimateGlobal, py::arg("self_pose"));
  m.def("tracker_names", &track::TrackerNames);

  // the commands: their summary.json as a dict (and their outputs written when `out` is given)
  m.def(
      "baselines",
      [](int episodes, std::uint64_t seed, int threads, const std::vector<std::string>& behaviors,
         const std::vector<std::string>& trackers, const std::vector<std::string>& sets, const std::string& out) {
        exp::Config c;
        const auto overrides = Take(exp::ApplyOverrides(c, "", sets));
        Check(c.Validate());
        exp::BaselinesOptions o;
        o.episodes = episodes;
        o.seed = seed;
        o.threads = threads;
        if (!behaviors.empty()) o.behaviors = behaviors;
        if (!trackers.empty()) o.trackers = trackers;
        const auto r = TakeWithoutGil([&] { return exp::RunBaselines(c, o); });
        if (!out.empty()) Check(exp::WriteBaselinesOutputs(r, overrides, out));
        return JsonToPython(exp::BaselinesSummaryJson(r, overrides));
      },
      py::arg("episodes") = 500, py::arg("seed") = 1, py::arg("threads") = 1,
      py::arg("behaviors") = std::vector<std::string>{}, py::arg("trackers") = std::vector<std::string>{},
      py::arg("sets") = std::vector<std::string>{}, py::arg("out") = "");
  m.def(
      "learn",
      [](double hours, int seeds, std::uint64_t seed, int threads, const std::vector<std::string>& trackers,
         int baseline_episodes, const std::vector<std::string>& sets, const std::string& out) {
        exp::Config c;
        const auto overrides = Take(exp::ApplyOverrides(c, "", sets));
        Check(c.Validate());
        exp::LearnOptions o;
        o.hours = hours;
        o.seeds = seeds;
        o.seed = seed;
        o.threads = threads;
        if (!trackers.empty()) o.trackers = trackers;
        o.baseline_episodes = baseline_episodes;
        o.overrides = overrides;
        const auto r = TakeWithoutGil([&] { return exp::RunLearn(c, o); });
        if (!out.empty()) Check(exp::WriteLearnOutputs(r, overrides, out));
        return JsonToPython(exp::LearnSummaryJson(r, overrides));
      },
      py::arg("hours") = 10.0, py::arg("seeds") = 2, py::arg("seed") = 1, py::arg("threads") = 1,
      py::arg("trackers") = std::vector<std::string>{}, py::arg("baseline_episodes") = 100,
      py::arg("sets") = std::vector<std::string>{}, py::arg("out") = "");
  m.def(
      "track",
      [](int runs, std::uint64_t seed, int seeds, int threads, const std::string& scenario,
         const std::vector<std::string>& sets, const std::string& out, const std::string& log) {
        exp::Config c;
        const auto overrides = Take(exp::ApplyOverrides(c, "", sets));
        Check(c.Validate());
        exp::TrackOptions o;
        o.runs = runs;
        o.seed = seed;
        o.seeds = seeds;
        o.threads = threads;
        o.scenario = scenario;
        o.keep_log = !log.empty();
        const auto r = TakeWithoutGil([&] { return exp::RunTrackExperiment(c, o); });
        if (!out.empty()) Check(exp::WriteTrackOutputs(r, overrides, out, log));
        return JsonToPython(exp::TrackSummaryJson(r, overrides));
      },
      py::arg("runs") = 15, py::arg("seed") = 1, py::arg("seeds") = 5, py::arg("threads") = 1,
      py::arg("scenario") = "soccer", py::arg("sets") = std::vector<std::string>{}, py::arg("out") = "",
      py::arg("log") = "");
}
