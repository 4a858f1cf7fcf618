#include "keepaway/state.h"

#include <gtest/gtest.h>

namespace ka::keepaway {
namespace {

TEST(State, CountsInTheGeneralForm) {
  EXPECT_EQ(NumStateVars(3, 1), 15);  // the paper
  EXPECT_EQ(NumStateVars(3, 2), 13 + 4);  // the 2D benchmark's 13 plus the humanoid angles
  EXPECT_EQ(NumStateVars(4, 3), 19 + 6);
  EXPECT_EQ(NumActions(3), 3);
}

// K1 at the origin facing +x, K2 at (3, 0), K3 at (0, 4), T1 at (1, 2), C at (0.5, 0.5), ball at (0.2, 0).
DecisionView HandScene() {
  DecisionView v;
  v.self = {{0, 0}, 0};
  v.ball = {0.2, 0};
  v.teammates = {{0, 4}, {3, 0}};  // K3 first: the state sorts by distance
  v.takers = {{1, 2}};
  v.centre = {0.5, 0.5};
  return v;
}

TEST(State, MatchesHandComputedGeometry) {
  const KeepawayState s = ComputeState(HandScene());
  ASSERT_EQ(s.vars.size(), 15u);
  ASSERT_EQ(s.teammate_order, (std::vector<int>{1, 0}));
  const double want[15] = {
      std::sqrt(0.5),                 // d(K1,C)
      3.0, 4.0,                       // d(K1,K2), d(K1,K3)
      std::sqrt(5.0),                 // d(K1,T1)
      std::hypot(2.5, 0.5),           // d(K2,C)
      std::hypot(0.5, 3.5),           // d(K3,C)
      std::hypot(0.5, 1.5),           // d(T1,C)
      std::sqrt(8.0),                 // d(K2,T1)
      std::sqrt(5.0),                 // d(K3,T1)
      std::atan2(2.0, 1.0),           // ang(K2,K1,T1): 63.4 deg
      kPi / 2 - std::atan2(2.0, 1.0), // ang(K3,K1,T1): 26.6 deg
      0.0,                            // K1 is behind the ball for a pass to K2
      kPi / 2 + std::atan(0.05),      // walk around: ball->K1 is (-0.2, 0), ball->behind(K3) is (0.2, -4)
      0.0,                            // facing K2 already
      kPi / 2 + std::atan(0.05),      // turn to heading(ball->K3) = atan2(4, -0.2)
  };
  for (int i = 0; i < 15; ++i) EXPECT_NEAR(s.vars[i], want[i], 1e-12) << "variable " << i;
}

TEST(State, LayoutIndexesTheVector) {
  // 4 vs 3: every index of the layout points at what it names
  DecisionView v;
  v.self = {{0, 0}, 0.3};
  v.ball = {0.3, 0.1};
  v.teammates = {{2, 0}, {0, 3}, {-4, 0}};
  v.takers = {{1, 1}, {-1, 2}, {2, -2}};
  v.centre = {0, 0};
  const KeepawayState s = ComputeState(v);
  const StateLayout L{4, 3};
  ASSERT_EQ(static_cast<int>(s.vars.size()), NumStateVars(4, 3));
  EXPECT_DOUBLE_EQ(s.vars[L.DistK1Keeper(4)], 4.0);
  EXPECT_DOUBLE_EQ(s.vars[L.DistK1Taker(1)], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.vars[L.DistK1Taker(3)], std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(s.vars[L.DistKeeperCentre(3)], 3.0);
  EXPECT_DOUBLE_EQ(s.vars[L.DistTakerCentre(2)], std::sqrt(5.0));
  // K2 = (2, 0): nearest taker (1, 1) at sqrt 2; K4 = (-4, 0): nearest (-1, 2) at sqrt 13
  EXPECT_DOUBLE_EQ(s.vars[L.MinDistKeeperTaker(2)], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.vars[L.MinDistKeeperTaker(4)], std::sqrt(13.0));
  // K3 = (0, 3): the lane to it is 45 deg from the taker at (1, 1) and 26.6 deg from (-1, 2): the smaller counts
  EXPECT_NEAR(s.vars[L.MinAngleKeeperTaker(3)], std::atan2(1.0, 2.0), 1e-12);
  EXPECT_EQ(L.TurnAngle(4), NumStateVars(4, 3) - 1);
  EXPECT_NEAR(s.vars[L.TurnAngle(2)], std::abs(NormalizeAngle(0.3 - Heading(Vec2{2, 0} - v.ball))), 1e-12);
}

}  // namespace
}  // namespace ka::keepaway
