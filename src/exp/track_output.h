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
// {"per_seed": [...], "n", "mean", "min", "max", "sd", "ci95"} of values over seeds (sd and ci95 null for one).
nlohmann::json SpreadJson(const std::vector<double>& per_seed);
// The human table: ours beside the paper's, and every tracker.
std::string FormatTrackTable(const TrackResult& r);
// summary.json, errors.csv, series.csv and the figures into `dir`; the
// per-cycle log to `log_path` when not empty.
Status WriteTrackOutputs(const TrackResult& r, const std::vector<std::string>& overrides, const std::string& dir,
                         const std::string& log_path);

// Common metadata every summary carries.
nlohmann::json RunMetadata(const std::string& command, std::uint64_t seed, const std::vector<std::string>& overrides);

}  // namespace ka::exp
