// True online Sarsa(lambda) (van Seijen & Sutton, "True Online TD(lambda)",
// ICML 2014; van Seijen, Mahmood, Pilarski, Machado & Sutton, "True Online
// Temporal-Difference Learning", JMLR 17, 2016; Sutton & Barto, 2nd ed.,
// Section 12.8), with dutch traces, for binary tile features and the SMDP
// reward (keepaway-facts.md 5.2). Per decision, with x the features of the
// previous (s, a), x' those of (s', a'), g = gamma^tau of this transition and
// g_prev that of the transition into s:
//   Q = w.x, Q' = w.x', delta = r + g Q' - Q
//   z = g_prev lambda z + (1 - step g_prev lambda z.x) x
//   w += step (delta + Q - Q_old) z - step (Q - Q_old) x
//   Q_old = Q'
// with step = alpha / active features, and Q' = 0 at the episode's end.
// With lambda = 0 it is the same update as Sarsa(0).
#pragma once

#include "rl/sarsa.h"

namespace ka::rl {

class TrueOnlineSarsaLambda : public TileCodedLearner {
 public:
  static constexpr std::string_view kKind = "true-online-sarsa";
  TrueOnlineSarsaLambda(const SarsaParams& params, TileCoder coder) : TileCodedLearner(params, std::move(coder)) {}
  std::string_view kind() const override { return kKind; }

 protected:
  int DoStart(std::span<const double> state, Rng& rng) override;
  int DoStep(double reward, double duration_s, std::span<const double> state, Rng& rng) override;
  void DoEnd(double reward) override;

 private:
  // The dutch-trace and weight update for the transition out of last_runs_,
  // with next_q = Q' (0 when terminal) and discount g.
  void Update(double reward, double discount, double next_q);
};

}  // namespace ka::rl
