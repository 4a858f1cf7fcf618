// The embedded simulator: SimSpark's 20 ms cycle, ball physics, Nao-sized
// robots, the restricted vision perceptor, say/hear, with SimSpark's action
// latency. One Simulator is one world; it is not thread-safe, and worlds
// share nothing, so experiments run many in parallel.
//
// Protocol per cycle, for every robot i:   Sense(i, &percepts)  ->  the
// agent decides  ->  Act(i, command);   then Step() once. A command given at
// cycle n acts from the step after the next one, so its effect is first seen
// in the percepts of cycle n+2 (SimSpark's measured latency).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/rng.h"
#include "sim/ball.h"
#include "sim/field.h"
#include "sim/hear.h"
#include "sim/io/camera.h"
#include "sim/io/command.h"
#include "sim/io/percept.h"
#include "sim/robot.h"
#include "sim/vision.h"

namespace ka::sim {

struct TimingParams {
  double cycle_s = 0.02;      // s, simulation step (simspark-facts.md 2.1)
  int action_delay_cycles = 1;  // cycles a command waits before it acts: reply to n acts in n+2 (simspark-measured.md)
};

// Every parameter of the simulator.
struct SimParams {
  TimingParams timing;
  FieldParams field;
  BallParams ball;
  RobotParams robot;
  CameraGeometry camera;
  VisionParams vision;
  HearParams hear;
  Status Validate() const;
};
void Describe(SimParams& p, ParamRegistry& r);
void DescribeCamera(CameraGeometry& g, ParamRegistry& r);

enum class Team : std::uint8_t { kLeft, kRight };

// Ground truth of one robot, for physics, scoring and evaluation.
struct RobotTruth {
  Team team = Team::kLeft;
  int unum = 1;
  RobotState state;
  Vec3 calibration;             // fixed vision calibration offset (m)
  int vision_phase = 0;         // cycle offset of this robot's camera
};

// The world's true state. Agents never see it; experiments read it to score
// and to measure errors.
struct WorldTruth {
  std::int64_t cycle = 0;
  double time_s = 0;
  BallState ball;
  std::vector<RobotTruth> robots;
  int last_touch = -1;          // index of the robot that last touched the ball
  long long kicks = 0, kick_misses = 0, falls = 0;
};

class Simulator {
 public:
  Simulator(const SimParams& params, std::uint64_t seed);

  // Adds a robot standing exactly at `pose`; returns its index.
  int AddRobot(Team team, int unum, const Pose2& pose);
  // Adds a robot as SimSpark's beam does: standing within the beam noise of
  // `commanded` (robot.beam_noise_*, uniform; the robot's own random stream).
  int BeamRobot(Team team, int unum, const Pose2& commanded);
  // Puts the ball at `pos` with velocity `vel` (as the trainer's command;
  // a nonzero velocity starts it sliding).
  void PlaceBall(Vec3 pos, Vec3 vel = {});
  // Moves a robot (beam): standing, motions cancelled.
  void PlaceRobot(int robot, const Pose2& pose);

  // The percepts robot i receives this cycle. `out` is reused to avoid allocation.
  void Sense(int robot, Percepts* out);
  // The command robot i sends this cycle.
  void Act(int robot, const Command& command);
  // Advances the world by one cycle.
  void Step();

  const WorldTruth& truth() const { return world_; }
  const SimParams& params() const { return params_; }
  int num_robots() const { return static_cast<int>(world_.robots.size()); }

 private:
  struct Pending {
    std::vector<Command> queue;  // commands waiting for their cycle, oldest first
  };
  int AddRobotAt(Team team, int unum, const Pose2& pose, bool beam);
  void ResolveKick(int i);
  void ResolveCollisions();
  // robot.walk_fall_rate_per_s: robot i may fall while it walks
  void MaybeFallWalking(int i);
  // A fall: lying and then getting up (robot.getup_time_s), the pose moved and turned by it.
  void Topple(RobotState& s);
  void DeliverSay(int speaker, const std::string& text);
  void SenseVision(int i, VisionFrame* out);

  SimParams params_;
  RobotStepFactors step_factors_;  // from params_ and the cycle length
  Rng physics_rng_;
  std::vector<Rng> robot_rngs_;   // motion noise per robot
  std::vector<Rng> vision_rngs_;  // vision noise per robot
  WorldTruth world_;
  std::vector<Pending> pending_;
  std::vector<Command> active_;   // the command acting in this step
  std::vector<std::vector<HeardMessage>> inbox_;  // heard next cycle
  std::vector<HearCapacity> hear_capacity_;
  std::vector<char> in_contact_;  // robot pairs touching in the last step (i * n + j)
  std::vector<Vec2> step_start_;  // robot positions before this cycle's motion
};

}  // namespace ka::sim
