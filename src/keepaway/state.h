// The state variables of the paper's Section IV-B in the general N vs M
// form, computed from the deciding keeper's world model only.
//
// With K1 the deciding keeper, K2..Kn the other keepers sorted by their
// distance to K1, T1..Tm the takers sorted by their distance to K1, C the
// region centre, B the ball and phi K1's heading, the vector is, in order:
//   d(K1,C); d(K1,Ki) i=2..n; d(K1,Tj) j=1..m; d(Ki,C) i=2..n; d(Tj,C) j=1..m;
//   min_j d(Ki,Tj) i=2..n; min_j ang(Ki,K1,Tj) i=2..n        (the 2D benchmark's
//   4n + 2m - 3, keepaway-facts.md 1.6; 11 for 3 vs 1)
//   ang(K1,B,Ki') i=2..n: the angle K1 must walk around the ball to stand
//       behind it for a pass to Ki (Ki' is Ki mirrored through B);
//   |phi - heading(B->Ki)| i=2..n: the angle K1 must turn before that pass.
// That is 4n + 2m - 3 + 2(n - 1) variables: 15 for the paper's 3 vs 1.
// Distances in metres, angles in radians in [0, pi].
#pragma once

#include <span>
#include <vector>

#include "geometry/geometry.h"

namespace ka::keepaway {

int NumStateVars(int keepers, int takers);
// Actions: 0 is HOLD-BALL, a >= 1 is PASS-BALL to the a-th nearest teammate (K_{a+1}).
inline int NumActions(int keepers) { return keepers; }

// What the deciding keeper believes.
struct DecisionView {
  Pose2 self;                     // K1
  Vec2 ball;                      // B
  std::vector<Vec2> teammates;    // the other keepers, any order
  std::vector<Vec2> takers;       // any order
  Vec2 centre;                    // C
};

struct KeepawayState {
  std::vector<double> vars;       // NumStateVars values, in the order above
  std::vector<int> teammate_order;  // teammate_order[a - 1]: index into DecisionView::teammates of action a's receiver
};

// Computes the state; view.teammates.size() + 1 keepers, view.takers.size() takers (>= 1).
KeepawayState ComputeState(const DecisionView& view);

// Indices into the vector, for policies that read particular variables.
struct StateLayout {
  int keepers = 3, takers = 1;
  int DistK1Centre() const { return 0; }
  int DistK1Keeper(int i) const { return i - 1; }                         // i = 2..n
  int DistK1Taker(int j) const { return keepers - 1 + j; }                // j = 1..m
  int DistKeeperCentre(int i) const { return keepers + takers + i - 2; }  // i = 2..n
  int DistTakerCentre(int j) const { return 2 * keepers + takers - 2 + j; }
  int MinDistKeeperTaker(int i) const { return 2 * keepers + 2 * takers + i - 3; }
  int MinAngleKeeperTaker(int i) const { return 3 * keepers + 2 * takers + i - 4; }
  int WalkAroundAngle(int i) const { return 4 * keepers + 2 * takers + i - 5; }
  int TurnAngle(int i) const { return 5 * keepers + 2 * takers + i - 6; }
};

}  // namespace ka::keepaway
