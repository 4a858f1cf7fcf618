#include "exp/stats.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ka::exp {

double StudentT95(long long dof) {
  static const double kTable[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                  2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                                  2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof <= 0) return 0;
  if (dof <= 30) return kTable[dof];
  // large samples: the normal quantile plus the first correction term
  return 1.959964 + 2.4 / static_cast<double>(dof);
}

MeanCi Summarize(std::span<const double> xs) {
  MeanCi r;
  r.n = static_cast<long long>(xs.size());
  if (xs.empty()) return r;
  double sum = 0;
  for (double x : xs) sum += x;
  r.mean = sum / static_cast<double>(r.n);
  if (r.n > 1) {
    double ss = 0;
    for (double x : xs) ss += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(ss / static_cast<double>(r.n - 1));
    r.ci95 = StudentT95(r.n - 1) * r.sd / std::sqrt(static_cast<double>(r.n));
  }
  return r;
}

Spread SpreadOf(std::span<const double> xs) {
  Spread s;
  s.mean_ci = Summarize(xs);
  if (xs.empty()) return s;
  s.min = s.max = xs[0];
  for (double x : xs) {
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  return s;
}

PairedChange PairedRelativeChange(std::span<const double> a, std::span<const double> b) {
  PairedChange c;
  const std::size_t n = std::min(a.size(), b.size());
  c.n = static_cast<long long>(n);
  if (n == 0) return c;
  double sa = 0, sb = 0;
  for (std::size_t i = 0; i < n; ++i) sa += a[i], sb += b[i];
  const double ma = sa / static_cast<double>(n), mb = sb / static_cast<double>(n);
  if (!(ma > 0)) return c;
  const double r = mb / ma;
  c.pct = 100.0 * (r - 1.0);
  if (n > 1) {
    double ss = 0;
    for (std::size_t i = 0; i < n; ++i) ss += (b[i] - r * a[i]) * (b[i] - r * a[i]);
    const double sd = std::sqrt(ss / static_cast<double>(n - 1));
    c.ci95_pct = 100.0 * StudentT95(c.n - 1) * sd / (std::sqrt(static_cast<double>(n)) * ma);
  }
  return c;
}

double Median(std::span<const double> xs) {
  if (xs.empty()) return 0;
  std::vector<double> v(xs.begin(), xs.end());
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace ka::exp
