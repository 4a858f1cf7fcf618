// `keepaway3d sweep`: a parameter study. A plan (TOML) names one experiment
// command (track, baselines or learn) with its fixed options, a grid or a
// list of parameter overrides, and the root seeds; every (configuration,
// seed) pair is a cell, run in-process through the experiment's own
// functions and output writers into DIR/cells/<cell id>/.
//
// A cell is complete when its marker DIR/cells/<id>/cell.json is there: a
// cell is written into a temporary directory and renamed into place with
// the marker inside, so a killed run leaves either a whole cell or none, and
// a rerun runs only the missing cells. The merge reads the cells' markers in
// the plan's order, so sweep.csv and summary.json do not depend on how many
// processes ran the cells, in which order, or which were resumed. Wall times
// stay out of both: each cell's is in its own outputs, each run's in
// DIR/timing/.
//
// Output layout (DIR = --out):
//   plan.json            the plan as understood (canonical); a rerun must bring the same plan
//   cells/<id>/          a cell's own outputs (the command's summary.json, CSVs, figures) and cell.json
//   sweep.csv            one row per cell: configuration, swept values, seed, headline numbers
//   summary.json         per configuration: mean and 95 % CI of every headline number, cells, seeds
//   sweep.png, sweep_plot.csv   the plotted headline(s) against the swept parameter(s)
//   timing/<run>.json    wall time and cells per second of each run (not part of the result)
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/baselines.h"
#include "exp/learn.h"
#include "exp/track_experiment.h"

namespace ka::exp {

// One configuration: the values of the swept keys (text as applied).
struct SweepConfiguration {
  std::string id;                                          // c00, c01, ... in plan order
  std::vector<std::pair<std::string, std::string>> values; // key, value; in swept-key order
};

struct SweepPlan {
  std::string command;               // track, baselines or learn
  TrackOptions track;                // the fixed options of the command named (the others unused)
  BaselinesOptions baselines;
  LearnOptions learn;
  nlohmann::json options;            // the fixed options as given, for the record and the markers
  std::vector<std::string> fixed;    // key=value for every configuration: [set], then --config / --set
  bool grid = true;                  // [grid] (every combination) or [[configs]] (a list)
  std::vector<std::string> swept;    // the keys that vary, in order
  std::vector<SweepConfiguration> configurations;
  std::vector<std::uint64_t> seeds;  // root seeds, each a cell per configuration
  std::vector<std::string> headlines;  // dotted paths into a cell's summary.json
  std::vector<std::string> plot;       // the headlines drawn, one panel each
};

// Parses and checks a plan: every configuration's overrides are applied to
// the defaults and validated, so bad input is found before anything is
// written. `extra_fixed` (key=value, from --config / --set) follow the plan's
// [set]; a configuration's swept values come last. `name` starts errors.
Result<SweepPlan> ParseSweepPlan(std::string_view toml_text, const std::string& name,
                                 const std::vector<std::string>& extra_fixed = {});
Result<SweepPlan> LoadSweepPlan(const std::string& path, const std::vector<std::string>& extra_fixed = {});
// The plan in canonical form (what plan.json holds).
nlohmann::json SweepPlanJson(const SweepPlan& plan);
// The overrides of configuration `c`: the fixed ones, then its swept values.
std::vector<std::string> ConfigurationOverrides(const SweepPlan& plan, int c);

struct SweepCell {
  int index = 0;           // position in plan order (configuration-major, seeds in plan order)
  int configuration = 0;   // into plan.configurations
  std::uint64_t seed = 0;
  std::string id;          // <configuration id>-s<seed>
};
std::vector<SweepCell> SweepCells(const SweepPlan& plan);

// A share of the cells: the I-th of N (1-based), cells I-1, I-1+N, ...
struct SweepShard {
  int index = 1, count = 1;
  bool Holds(const SweepCell& cell) const { return cell.index % count == index - 1; }
};
// "I/N" with 1 <= I <= N.
Result<SweepShard> ParseSweepShard(std::string_view spec);

// Creates DIR and writes plan.json, or checks that an existing plan.json is
// this plan's (a different plan in the same DIR is refused).
Status PrepareSweepDir(const SweepPlan& plan, const std::string& dir);
// A cell is done when its marker is there and records this cell of this plan.
bool SweepCellDone(const SweepPlan& plan, const SweepCell& cell, const std::string& dir);

// Runs one cell into a temporary directory and renames it into place.
// Returns the cell's wall seconds.
Result<double> RunSweepCell(const SweepPlan& plan, const SweepCell& cell, const std::string& dir);

struct SweepRunOptions {
  SweepShard shard;          // the share this process runs
  int threads = 1;           // cells run at a time (each cell single-threaded)
  long long max_cells = -1;  // stop after running this many (-1: no limit); for time-limited jobs and tests
  bool progress = false;     // a progress line on stderr
};
struct SweepRunStats {
  int share = 0;             // cells in the share
  int run = 0, reused = 0;   // run now, found complete
  int left = 0;              // not run (max_cells reached)
  double wall_seconds = 0;
};
// Runs the share's cells that are not done.
Result<SweepRunStats> RunSweepShare(const SweepPlan& plan, const std::string& dir, const SweepRunOptions& options);

// The cells not done, in plan order.
std::vector<SweepCell> MissingSweepCells(const SweepPlan& plan, const std::string& dir);
// Merges every cell into sweep.csv, summary.json and the plot, and returns
// the summary; an error naming the first missing cell (and writing nothing)
// when not all are done, or when the cells were made by different builds.
Result<nlohmann::json> MergeSweep(const SweepPlan& plan, const std::string& dir);
// The printed table: per configuration, the swept values and the plotted headlines.
std::string FormatSweepTable(const SweepPlan& plan, const nlohmann::json& summary);

// Writes DIR/timing/<name>.json: wall seconds and cells per second of a run.
Status WriteSweepTiming(const std::string& dir, const std::string& name, const nlohmann::json& timing);

}  // namespace ka::exp
