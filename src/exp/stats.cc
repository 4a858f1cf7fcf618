#include "exp/stats.h"

#include <cmath>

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

}  // namespace ka::exp
