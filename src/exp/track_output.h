// Writes `track` results: summary.json, CSVs, Figures 1-2, the printed table.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exp/config.h"
#include "exp/track_experiment.h"

namespace ka::exp {

// The paper's Table I, to stand beside ours.
struct PaperTable1 {
  static constexpr double kNaiveX = 0.038, kEkfX = 0.029, kImprX = 23.6;
  static constexpr double kNaiveY = 0.081, kEkfY = 0.062, kImprY = 23.4;
};

nlohmann::json TrackSummaryJson(const TrackResult& r, const std::vector<std::string>& overrides);
// Table I's EKF improvement over naive (%) on one axis, root seed by root seed.
std::vector<double> Table1ImprovementsOverSeeds(const TrackResult& r, bool x_axis);
// {"per_seed": [...], "n", "mean", "min", "max", "sd", "ci95"} of values over seeds (sd and ci95 null for one).
nlohmann::json SpreadJson(const std::vector<double>& per_seed);
// The human table: ours beside the paper's, and every tracker.
std::string FormatTrackTable(const TrackResult& r);
// summary.json, errors.csv, series.csv and the figures into `dir`; the
// per-cycle log to `log_path` when not empty.
Status WriteTrackOutputs(const TrackResult& r, const std::vector<std::string>& overrides, const std::string& dir,
                         const std::string& log_path);

// Common metadata every summary carries.
// A value that means nothing without data (a mean over nothing, a speed
// without a wall time) is null in summary.json, not 0.
inline nlohmann::json OrNull(bool has_data, double v) { return has_data ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json RunMetadata(const std::string& command, std::uint64_t seed, const std::vector<std::string>& overrides);

}  // namespace ka::exp
