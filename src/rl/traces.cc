#include "rl/traces.h"

#include <algorithm>
#include <cmath>

#include "core/status.h"

namespace ka::rl {
namespace {
// Smallest minimum used once the list overflows with a zero minimum.
constexpr double kOverflowFloor = 1e-12;
}  // namespace

SparseTraces::SparseTraces(int num_features, int capacity, double min_trace)
    : value_(static_cast<std::size_t>(num_features), 0.0),
      pos_(static_cast<std::size_t>(num_features), -1),
      capacity_(capacity),
      min_trace_(min_trace) {
  KA_CHECK(num_features >= 0 && capacity > 0 && min_trace >= 0);
  list_.reserve(static_cast<std::size_t>(std::min(capacity, num_features)));
}

void SparseTraces::Set(int f, double v) {
  const std::size_t i = static_cast<std::size_t>(f);
  if (v == 0.0) {
    Remove(f);
    return;
  }
  if (pos_[i] < 0) {
    // make room by raising the minimum, as the 2D learner does
    while (static_cast<int>(list_.size()) >= capacity_) {
      min_trace_ = std::max(min_trace_ * 1.1, kOverflowFloor);
      Cull();
    }
    pos_[i] = static_cast<int>(list_.size());
    list_.push_back(f);
  }
  value_[i] = v;
}

void SparseTraces::Remove(int f) {
  const std::size_t i = static_cast<std::size_t>(f);
  const int p = pos_[i];
  if (p < 0) return;
  // swap the last entry into the hole
  const int last = list_.back();
  list_[static_cast<std::size_t>(p)] = last;
  pos_[static_cast<std::size_t>(last)] = p;
  list_.pop_back();
  pos_[i] = -1;
  value_[i] = 0.0;
}

void SparseTraces::Clear() {
  for (int f : list_) {
    value_[static_cast<std::size_t>(f)] = 0.0;
    pos_[static_cast<std::size_t>(f)] = -1;
  }
  list_.clear();
}

void SparseTraces::Cull() {
  // walk backwards so a swap-removal never skips an entry
  for (std::size_t k = list_.size(); k-- > 0;) {
    const int f = list_[k];
    if (std::fabs(value_[static_cast<std::size_t>(f)]) < min_trace_) Remove(f);
  }
}

void SparseTraces::Scale(double factor) {
  if (factor == 0.0) {
    Clear();
    return;
  }
  VisitAndScale(factor, [](int, double) {});
}

bool SparseTraces::Restore(std::span<const int> indices, std::span<const double> values, double min_trace) {
  if (indices.size() != values.size() || static_cast<int>(indices.size()) > capacity_) return false;
  if (!(min_trace >= 0) || !std::isfinite(min_trace)) return false;
  Clear();
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const int f = indices[k];
    const double v = values[k];
    const bool bad = f < 0 || f >= num_features() || pos_[static_cast<std::size_t>(f)] >= 0 || v == 0.0 ||
                     !std::isfinite(v);
    if (bad) {
      Clear();
      return false;
    }
    pos_[static_cast<std::size_t>(f)] = static_cast<int>(list_.size());
    list_.push_back(f);
    value_[static_cast<std::size_t>(f)] = v;
  }
  min_trace_ = min_trace;
  return true;
}

}  // namespace ka::rl
