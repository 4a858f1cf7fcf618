// `keepaway3d reproduce`: the paper's Table I (track), Table II (baselines)
// and Figure 5 (learn), plus two experiments beyond the paper (an improved
// pass skill; true online Sarsa(lambda)), into one directory with REPORT.md
// beside the paper's numbers.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/status.h"
#include "exp/config.h"

namespace ka::exp {

struct ReproduceOptions {
  bool quick = false;        // the small version (under two minutes)
  std::uint64_t seed = 1;
  int threads = 2;
  std::string out = "out";
  // progress lines ("track: ...") for stderr
  std::function<void(const std::string&)> progress;
};

// The sizes of each part, by version (docs/reproduce.md explains the choice).
struct ReproducePlan {
  int track_runs = 15;
  int track_seeds = 5;       // Table I over root seeds seed .. seed+4, 15 runs each
  int baseline_episodes = 300;
  double learn_hours = 10;
  int learn_seeds = 3;
  double extra_hours = 10;   // the two experiments beyond the paper
  int extra_seeds = 2;
};
ReproducePlan MakePlan(bool quick);

// The overrides of the improved pass skill (docs/reproduce.md).
const std::vector<std::string>& ImprovedPassOverrides();

// Runs everything and writes `out`/{track,baselines,learn,learn_improved_pass,
// learn_true_online}/, `out`/summary.json and `out`/REPORT.md.
Status RunReproduce(const Config& c, const std::vector<std::string>& overrides, const ReproduceOptions& o);

}  // namespace ka::exp
