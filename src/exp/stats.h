// Summary statistics for experiment outputs.
#pragma once

#include <span>

namespace ka::exp {

struct MeanCi {
  double mean = 0;
  double ci95 = 0;  // half-width of the 95 % confidence interval of the mean (Student t)
  double sd = 0;
  long long n = 0;
};
MeanCi Summarize(std::span<const double> xs);
// The median (the mean of the middle two for an even count); 0 for none.
double Median(std::span<const double> xs);
// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom.
double StudentT95(long long dof);

// A mean over independent repetitions (seeds) with its spread.
struct Spread {
  MeanCi mean_ci;
  double min = 0, max = 0;
};
Spread SpreadOf(std::span<const double> xs);

// The relative change 100 (mean(b) - mean(a)) / mean(a) of paired samples
// (a[i] and b[i] on the same episode), with a 95 % confidence half-width
// from the delta method: the sd of b[i] - r a[i], r = mean(b) / mean(a).
// Pairing removes the episodes' shared variation from the interval.
struct PairedChange {
  double pct = 0, ci95_pct = 0;
  long long n = 0;
};
PairedChange PairedRelativeChange(std::span<const double> a, std::span<const double> b);

}  // namespace ka::exp
