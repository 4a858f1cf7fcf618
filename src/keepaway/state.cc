#include "keepaway/state.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/status.h"

namespace ka::keepaway {

int NumStateVars(int keepers, int takers) { return 4 * keepers + 2 * takers - 3 + 2 * (keepers - 1); }

// Indices of `pts` sorted by distance to `from`, ties by index.
static std::vector<int> SortedByDistance(const std::vector<Vec2>& pts, Vec2 from) {
  std::vector<int> idx(pts.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return SquaredNorm(pts[a] - from) < SquaredNorm(pts[b] - from); });
  return idx;
}

KeepawayState ComputeState(const DecisionView& v) {
  KA_CHECK(!v.takers.empty());
  const int n = static_cast<int>(v.teammates.size()) + 1;
  const int m = static_cast<int>(v.takers.size());
  const Vec2 k1 = v.self.p;
  KeepawayState s;
  s.teammate_order = SortedByDistance(v.teammates, k1);
  const std::vector<int> taker_order = SortedByDistance(v.takers, k1);
  std::vector<Vec2> ks, ts;
  for (int i : s.teammate_order) ks.push_back(v.teammates[i]);
  for (int j : taker_order) ts.push_back(v.takers[j]);
  auto& x = s.vars;
  x.reserve(static_cast<std::size_t>(NumStateVars(n, m)));

  // the 2D benchmark's distances
  x.push_back(Distance(k1, v.centre));
  for (const Vec2& k : ks) x.push_back(Distance(k1, k));
  for (const Vec2& t : ts) x.push_back(Distance(k1, t));
  for (const Vec2& k : ks) x.push_back(Distance(k, v.centre));
  for (const Vec2& t : ts) x.push_back(Distance(t, v.centre));
  // each receiver's nearest taker, and the pass lane's smallest angle to a taker
  for (const Vec2& k : ks) {
    double d = std::numeric_limits<double>::infinity();
    for (const Vec2& t : ts) d = std::min(d, Distance(k, t));
    x.push_back(d);
  }
  for (const Vec2& k : ks) {
    double a = kPi;
    for (const Vec2& t : ts) a = std::min(a, AngleAt(k, k1, t));
    x.push_back(a);
  }
  // the humanoid's extra angles: walk around the ball, then turn (paper Figure 4)
  for (const Vec2& k : ks) {
    const Vec2 behind = v.ball + (v.ball - k);  // K mirrored through the ball: where the kicker must stand
    x.push_back(AngleAt(k1, v.ball, behind));
  }
  for (const Vec2& k : ks) x.push_back(std::abs(NormalizeAngle(v.self.theta - Heading(k - v.ball))));
  KA_CHECK(static_cast<int>(x.size()) == NumStateVars(n, m));
  return s;
}

}  // namespace ka::keepaway
