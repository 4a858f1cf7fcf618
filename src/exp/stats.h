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
// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom.
double StudentT95(long long dof);

}  // namespace ka::exp
