// The sweep's cells (run, marked complete, found) and the merge.
#include "exp/sweep.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>

#include "core/io.h"
#include "core/params.h"
#include "core/version.h"
#include "exp/parallel.h"
#include "exp/plot.h"
#include "exp/stats.h"
#include "exp/track_output.h"

namespace ka::exp {

namespace fs = std::filesystem;

namespace {

std::string CellPath(const std::string& dir, const SweepCell& cell) { return (fs::path(dir) / "cells" / cell.id).string(); }

// What a cell is: its marker records it, and a rerun must find the same.
nlohmann::json CellSpec(const SweepPlan& plan, const SweepCell& cell) {
  return {{"cell", cell.id},
          {"configuration", plan.configurations[static_cast<std::size_t>(cell.configuration)].id},
          {"seed", cell.seed},
          {"command", plan.command},
          {"options", plan.options},
          {"overrides", ConfigurationOverrides(plan, cell.configuration)}};
}

Result<nlohmann::json> ReadJson(const std::string& path) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return Status::Error(path + ": not JSON");
  return j;
}

// The marker of a complete cell, or an error.
Result<nlohmann::json> ReadMarker(const SweepPlan& plan, const SweepCell& cell, const std::string& dir) {
  const std::string path = (fs::path(CellPath(dir, cell)) / "cell.json").string();
  std::error_code ec;
  if (!fs::exists(path, ec)) return Status::Error("cell " + cell.id + " is not done");
  auto j = ReadJson(path);
  if (!j.ok()) return j.status();
  if (!j->is_object() || !j->contains("spec") || (*j)["spec"] != CellSpec(plan, cell) || !j->contains("headlines"))
    return Status::Error(path + " is not this plan's cell " + cell.id);
  return j;
}

// Each headline number of the cell's summary.json (null when absent or not a number).
nlohmann::json Headlines(const SweepPlan& plan, const nlohmann::json& summary) {
  nlohmann::json h = nlohmann::json::object();
  for (const auto& path : plan.headlines) {
    std::string pointer = "/" + path;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    const nlohmann::json::json_pointer p(pointer);
    const bool number = summary.contains(p) && summary.at(p).is_number();
    h[path] = number ? summary.at(p) : nlohmann::json(nullptr);
  }
  return h;
}

// Runs the command of the plan with one cell's configuration and seed into `out`.
Status RunCommand(const SweepPlan& plan, const SweepCell& cell, const std::string& out) {
  const std::vector<std::string> overrides = ConfigurationOverrides(plan, cell.configuration);
  Config config;
  auto applied = ApplyOverrides(config, "", overrides);
  if (!applied.ok()) return applied.status();
  if (plan.command == "track") {
    TrackOptions o = plan.track;
    o.seed = cell.seed;
    auto r = RunTrackExperiment(config, o);
    if (!r.ok()) return r.status();
    return WriteTrackOutputs(*r, *applied, out, "");
  }
  if (plan.command == "baselines") {
    BaselinesOptions o = plan.baselines;
    o.seed = cell.seed;
    auto r = RunBaselines(config, o);
    if (!r.ok()) return r.status();
    return WriteBaselinesOutputs(*r, *applied, out);
  }
  LearnOptions o = plan.learn;
  o.seed = cell.seed;
  o.overrides = *applied;
  auto r = RunLearn(config, o);
  if (!r.ok()) return r.status();
  return WriteLearnOutputs(*r, *applied, out);
}

std::string HostName() {
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) != 0) return "host";
  return host;
}

}  // namespace

Status PrepareSweepDir(const SweepPlan& plan, const std::string& dir) {
  const std::string path = (fs::path(dir) / "plan.json").string();
  const std::string text = SweepPlanJson(plan).dump(2) + "\n";
  std::error_code ec;
  if (fs::exists(path, ec)) {
    auto had = ReadFile(path);
    if (!had.ok()) return had.status();
    if (*had != text) return Status::Error(path + " holds a different plan (use another --out, or the same plan)");
    return Status::Ok();
  }
  KA_RETURN_IF_ERROR(EnsureDirectory((fs::path(dir) / "cells").string()));
  return WriteFileAtomic(path, text);
}

bool SweepCellDone(const SweepPlan& plan, const SweepCell& cell, const std::string& dir) {
  return ReadMarker(plan, cell, dir).ok();
}

Result<double> RunSweepCell(const SweepPlan& plan, const SweepCell& cell, const std::string& dir) {
  const auto start = std::chrono::steady_clock::now();
  const std::string final_dir = CellPath(dir, cell);
  // a private temporary directory beside the cell's (unique across processes and hosts)
  const std::string tmp = (fs::path(dir) / "cells" / (".tmp-" + cell.id + "-" + HostName() + "-" + std::to_string(getpid())))
                              .string();
  std::error_code ec;
  fs::remove_all(tmp, ec);
  KA_RETURN_IF_ERROR(EnsureDirectory(tmp));
  Status ran = RunCommand(plan, cell, tmp);
  if (!ran.ok()) {
    fs::remove_all(tmp, ec);
    return Status::Error("cell " + cell.id + ": " + ran.message());
  }
  // the marker, last: the cell's spec and its headline numbers
  auto summary = ReadJson((fs::path(tmp) / "summary.json").string());
  if (!summary.ok()) {
    fs::remove_all(tmp, ec);
    return summary.status();
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json marker = {{"spec", CellSpec(plan, cell)},
                           {"headlines", Headlines(plan, *summary)},
                           {"version", kVersion},
                           {"revision", SourceRevision()},
                           {"source_modified", SourceModified()},
                           {"wall_seconds", wall_s}};
  KA_RETURN_IF_ERROR(WriteFileAtomic((fs::path(tmp) / "cell.json").string(), marker.dump(2) + "\n"));
  // into place: a stale, incomplete cell directory goes first
  if (fs::exists(final_dir, ec)) {
    if (SweepCellDone(plan, cell, dir)) {
      fs::remove_all(tmp, ec);
      return wall_s;
    }
    fs::remove_all(final_dir, ec);
  }
  fs::rename(tmp, final_dir, ec);
  if (ec) {
    // another process may have put the same cell in place meanwhile
    if (SweepCellDone(plan, cell, dir)) {
      fs::remove_all(tmp, ec);
      return wall_s;
    }
    return Status::Error("cannot move " + tmp + " to " + final_dir + ": " + ec.message());
  }
  return wall_s;
}

Result<SweepRunStats> RunSweepShare(const SweepPlan& plan, const std::string& dir, const SweepRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SweepRunStats stats;
  std::vector<SweepCell> todo;
  for (const auto& cell : SweepCells(plan)) {
    if (!options.shard.Holds(cell)) continue;
    ++stats.share;
    if (SweepCellDone(plan, cell, dir)) ++stats.reused;
    else todo.push_back(cell);
  }
  if (options.max_cells >= 0 && static_cast<long long>(todo.size()) > options.max_cells) {
    stats.left = static_cast<int>(todo.size() - static_cast<std::size_t>(options.max_cells));
    todo.resize(static_cast<std::size_t>(options.max_cells));
  }
  // the cells, `threads` at a time; each writes only its own directory
  std::vector<Status> status(todo.size(), Status::Ok());
  std::mutex mu;
  int finished = 0;
  ParallelFor(static_cast<int>(todo.size()), options.threads, [&](int i) {
    auto r = RunSweepCell(plan, todo[static_cast<std::size_t>(i)], dir);
    if (!r.ok()) status[static_cast<std::size_t>(i)] = r.status();
    std::lock_guard<std::mutex> lock(mu);
    ++finished;
    if (options.progress) std::fprintf(stderr, "\rsweep: %d / %zu cells", finished, todo.size());
  });
  if (options.progress && !todo.empty()) std::fprintf(stderr, "\n");
  for (const auto& s : status)
    if (!s.ok()) return s;
  stats.run = static_cast<int>(todo.size());
  stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

std::vector<SweepCell> MissingSweepCells(const SweepPlan& plan, const std::string& dir) {
  std::vector<SweepCell> missing;
  for (const auto& cell : SweepCells(plan))
    if (!SweepCellDone(plan, cell, dir)) missing.push_back(cell);
  return missing;
}

Status WriteSweepTiming(const std::string& dir, const std::string& name, const nlohmann::json& timing) {
  const std::string t = (fs::path(dir) / "timing").string();
  KA_RETURN_IF_ERROR(EnsureDirectory(t));
  return WriteFileAtomic((fs::path(t) / (name + ".json")).string(), timing.dump(2) + "\n");
}

}  // namespace ka::exp
