#include "rl/true_online_sarsa.h"

namespace ka::rl {

int TrueOnlineSarsaLambda::DoStart(std::span<const double> state, Rng& rng) {
  // z = 0, Q_old = 0, then the first decision
  traces_.Clear();
  q_old_ = 0.0;
  last_discount_ = 0.0;
  Evaluate(state);
  const int a = Select(rng);
  Remember(a);
  in_episode_ = true;
  ++decisions_;
  return a;
}

void TrueOnlineSarsaLambda::Update(double reward, double discount, double next_q) {
  const std::span<const int> x = last_runs_;
  // Q of the previous decision under the current weights, and the TD error
  const double q = Dot(x);
  const double delta = reward + discount * next_q - q;
  const double cz = step_ * (delta + q - q_old_);
  const double cx = step_ * (q - q_old_);
  if (direct_) {
    // lambda = 0, dense: z = x, so the update runs along x twice
    AddAlongRuns(x, cz);
    AddAlongRuns(x, -cx);
  } else {
    // dutch trace: decay by the previous transition's discount, then add x
    const double decay = last_discount_ * params_.lambda;
    double zx = 0.0;
    if (decay != 0.0) ForEachFeature(x, [&](int f) { zx += traces_.Get(f); });
    const double add = 1.0 - step_ * decay * zx;
    traces_.Scale(decay);
    ForEachFeature(x, [&](int f) { traces_.Add(f, add); });
    // weights along z, with the correction along x
    for (int f : traces_.indices()) w_[static_cast<std::size_t>(f)] += cz * traces_.Get(f);
    ForEachFeature(x, [&](int f) { w_[static_cast<std::size_t>(f)] -= cx; });
  }
  q_old_ = next_q;
  last_discount_ = discount;
}

int TrueOnlineSarsaLambda::DoStep(double reward, double duration_s, std::span<const double> state, Rng& rng) {
  // choose a' with the current weights, then learn from the transition
  Evaluate(state);
  const int a = Select(rng);
  if (learning_) Update(reward, Discount(duration_s), q_[static_cast<std::size_t>(a)]);
  Remember(a);
  ++decisions_;
  return a;
}

void TrueOnlineSarsaLambda::DoEnd(double reward) {
  // terminal: Q' = 0
  if (learning_) Update(reward, 1.0, 0.0);
  traces_.Clear();
  last_runs_.clear();
  in_episode_ = false;
  ++episodes_;
}

}  // namespace ka::rl
