// Eligibility traces kept sparse: only the nonzero entries are visited, as
// the 2D keepaway learner does (keepaway-facts.md 1.8: a list of nonzero
// traces, culled below a minimum, the minimum raised when the list is full).
#pragma once

#include <cmath>
#include <span>
#include <vector>

namespace ka::rl {

// Invariant: a feature is in the list exactly when its trace is nonzero,
// and pos_[f] is its place in the list (-1 when absent).
class SparseTraces {
 public:
  SparseTraces() = default;
  // num_features: length of the weight vector; capacity: most traces kept;
  // min_trace: traces whose magnitude falls below it are dropped by Scale.
  SparseTraces(int num_features, int capacity, double min_trace);

  double Get(int f) const { return value_[static_cast<std::size_t>(f)]; }
  // Sets trace f to v (v == 0 removes it). When the list is full, the
  // minimum is raised by 10 % and the small traces culled until there is room.
  void Set(int f, double v);
  void Add(int f, double v) { Set(f, Get(f) + v); }
  void Remove(int f);
  void Clear();
  // Multiplies every trace by `factor`, dropping those that fall below the
  // minimum; factor 0 clears.
  void Scale(double factor);
  // Calls fn(f, trace) for every nonzero trace, then scales it as Scale
  // does, in one pass over the list.
  template <class Fn>
  void VisitAndScale(double factor, Fn&& fn) {
    // walk backwards so a swap-removal only moves visited entries
    for (std::size_t k = list_.size(); k-- > 0;) {
      const int f = list_[k];
      double& v = value_[static_cast<std::size_t>(f)];
      fn(f, v);
      v *= factor;
      if (std::fabs(v) < min_trace_ || v == 0.0) Remove(f);
    }
  }

  int size() const { return static_cast<int>(list_.size()); }
  // The nonzero features, in list order.
  std::span<const int> indices() const { return list_; }
  int capacity() const { return capacity_; }
  double min_trace() const { return min_trace_; }
  int num_features() const { return static_cast<int>(value_.size()); }

  // Rebuilds the traces from a list (as indices() and Get() gave it) and a
  // minimum; false if an index is out of range, repeated, or a value is zero
  // or not finite, or the list exceeds the capacity.
  bool Restore(std::span<const int> indices, std::span<const double> values, double min_trace);

 private:
  void Cull();

  std::vector<double> value_;
  std::vector<int> pos_;
  std::vector<int> list_;
  int capacity_ = 0;
  double min_trace_ = 0.0;
};

}  // namespace ka::rl
