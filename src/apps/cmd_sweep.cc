// `keepaway3d sweep`: a parameter study from a plan, in one process, as one
// of N shares (--shard I/N, a Slurm array task), or on MPI ranks (--mpi);
// --merge joins the shares. See docs/sweep.md.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#ifdef KA_HAVE_MPI
#include <mpi.h>
#endif

#include "apps/commands.h"
#include "core/io.h"
#include "exp/sweep.h"
#include "exp/track_output.h"

namespace ka::apps {

namespace {

struct SweepArgs {
  CommonOptions common;
  std::string plan;
  std::string shard;
  bool mpi = false;
  bool merge = false;
  int threads = 1;
  long long max_cells = -1;
};

nlohmann::json TimingJson(const std::string& mode, int ranks, int threads, const exp::SweepRunStats& s) {
  return {{"mode", mode},
          {"ranks", ranks},
          {"threads_per_rank", threads},
          {"cells_in_share", s.share},
          {"cells_run", s.run},
          {"cells_reused", s.reused},
          {"cells_left", s.left},
          {"wall_seconds", s.wall_seconds},
          {"cells_per_second", exp::OrNull(s.wall_seconds > 0 && s.run > 0, s.run / s.wall_seconds)}};
}

void PrintRun(const char* what, const exp::SweepRunStats& s) {
  std::printf("%s: ran %d cells, %d already done, %d left; %.2f s", what, s.run, s.reused, s.left, s.wall_seconds);
  if (s.run > 0 && s.wall_seconds > 0) std::printf(", %.3f cells/s", s.run / s.wall_seconds);
  std::printf("\n");
}

// Merges and prints the table; the exit status.
int MergeAndPrint(const exp::SweepPlan& plan, const std::string& out) {
  auto merged = exp::MergeSweep(plan, out);
  if (!merged.ok()) return BadInput("sweep: " + merged.status().message());
  std::printf("%s", exp::FormatSweepTable(plan, *merged).c_str());
  std::printf("outputs in %s\n", out.c_str());
  return 0;
}

Result<exp::SweepPlan> Plan(const SweepArgs& a) {
  auto lc = LoadConfig(a.common);
  if (!lc.ok()) return lc.status();
  return exp::LoadSweepPlan(a.plan, lc->overrides);
}

// One process: every cell (or one share of them), then the merge.
int RunLocal(const SweepArgs& a) {
  exp::SweepShard shard;
  if (!a.shard.empty()) {
    auto s = exp::ParseSweepShard(a.shard);
    if (!s.ok()) return BadInput(s.status());
    shard = *s;
  }
  auto plan = Plan(a);
  if (!plan.ok()) return BadInput(plan.status());
  const std::string& out = a.common.out;
  if (a.merge) {
    // nothing is written unless every cell is there
    if (!std::filesystem::exists(std::filesystem::path(out) / "plan.json"))
      return BadInput("sweep --merge: " + out + " holds no sweep (no plan.json); run the shards first");
    if (Status s = exp::PrepareSweepDir(*plan, out); !s.ok()) return BadInput(s);
    return MergeAndPrint(*plan, out);
  }
  if (Status s = exp::PrepareSweepDir(*plan, out); !s.ok()) return BadInput(s);
  exp::SweepRunOptions ro{shard, a.threads, a.max_cells, isatty(2) != 0};
  auto stats = exp::RunSweepShare(*plan, out, ro);
  if (!stats.ok()) return BadInput(stats.status());
  const bool sharded = !a.shard.empty();
  const std::string name = sharded ? "shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) : "single";
  if (Status s = exp::WriteSweepTiming(out, name, TimingJson(sharded ? "shard" : "single", 1, a.threads, *stats)); !s.ok())
    return BadInput(s);
  PrintRun(sharded ? ("sweep shard " + a.shard).c_str() : "sweep", *stats);
  if (sharded) {
    std::printf("merge with: keepaway3d sweep %s --merge --out %s (when every shard is done)\n", a.plan.c_str(), out.c_str());
    return 0;
  }
  if (stats->left > 0) {
    std::printf("%d cells left (--max-cells); run again to continue\n", stats->left);
    return 0;
  }
  return MergeAndPrint(*plan, out);
}

#ifdef KA_HAVE_MPI
// Every rank runs its share (cell i on rank i mod N), rank 0 merges.
int RunMpi(const SweepArgs& a) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  auto finish = [](int code) {
    MPI_Finalize();
    return code;
  };
  // the same plan on every rank; rank 0 alone speaks for bad input
  auto plan = Plan(a);
  if (!plan.ok()) return finish(rank == 0 ? BadInput(plan.status()) : 2);
  int ok = 1;
  if (rank == 0) {
    Status s = exp::PrepareSweepDir(*plan, a.common.out);
    if (!s.ok()) {
      BadInput(s);
      ok = 0;
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (!ok) return finish(2);
  const auto start = std::chrono::steady_clock::now();
  exp::SweepRunOptions ro{exp::SweepShard{rank + 1, size}, a.threads, a.max_cells, rank == 0 && isatty(2) != 0};
  auto stats = exp::RunSweepShare(*plan, a.common.out, ro);
  if (!stats.ok()) BadInput("sweep rank " + std::to_string(rank) + ": " + stats.status().message());
  // the counts of every rank, summed on rank 0
  int mine[4] = {stats.ok() ? 0 : 1, stats.ok() ? stats->share : 0, stats.ok() ? stats->run : 0, stats.ok() ? stats->reused : 0};
  int left_mine = stats.ok() ? stats->left : 0;
  int all[4] = {0, 0, 0, 0}, left = 0;
  MPI_Allreduce(mine, all, 4, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&left_mine, &left, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (all[0] > 0) return finish(2);
  int code = 0;
  if (rank == 0) {
    exp::SweepRunStats total;
    total.share = all[1];
    total.run = all[2];
    total.reused = all[3];
    total.left = left;
    total.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Status s = exp::WriteSweepTiming(a.common.out, "mpi-" + std::to_string(size), TimingJson("mpi", size, a.threads, total));
    if (!s.ok()) code = BadInput(s);
    PrintRun(("sweep on " + std::to_string(size) + " ranks").c_str(), total);
    if (code == 0 && left > 0) std::printf("%d cells left (--max-cells); run again to continue\n", left);
    else if (code == 0) code = MergeAndPrint(*plan, a.common.out);
  }
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return finish(code);
}
#endif

int RunSweep(const SweepArgs& a) {
  if (a.mpi) {
    if (!a.shard.empty()) return BadInput("sweep: --mpi and --shard exclude each other (the ranks are the shards)");
    if (a.merge) return BadInput("sweep: --mpi merges by itself; --merge is for --shard runs");
#ifdef KA_HAVE_MPI
    return RunMpi(a);
#else
    return BadInput("sweep --mpi: this keepaway3d was built without MPI (install libopenmpi-dev and rebuild, or use --shard I/N)");
#endif
  }
  if (a.merge && !a.shard.empty()) return BadInput("sweep: --merge joins every shard; give it without --shard");
  if (a.merge && a.max_cells >= 0) return BadInput("sweep: --merge runs no cell; --max-cells does not go with it");
  return RunLocal(a);
}

}  // namespace

void RegisterSweep(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("sweep", "a parameter study: every (configuration, seed) cell of a plan, merged; "
                                          "resumable, on MPI ranks or as Slurm array shards (docs/sweep.md)");
  static SweepArgs a;
  AddCommonOptions(cmd, &a.common);
  cmd->add_option("plan", a.plan, "the plan (TOML): command, [options], [set], [grid] or [[configs]], seeds")->required();
  cmd->add_option("--threads", a.threads, "cells run at a time in this process (results do not depend on it)")
      ->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--shard", a.shard, "run only the I-th of N shares of the cells, I/N (a Slurm array task)");
  cmd->add_flag("--merge", a.merge, "merge the cells of every shard (refused while any is missing)");
  cmd->add_flag("--mpi", a.mpi, "share the cells among the MPI ranks (mpirun -n N ...); rank 0 merges");
  cmd->add_option("--max-cells", a.max_cells, "run at most K cells now, then stop without merging (a time-limited job)")
      ->check(CLI::Range(0LL, 1000000000LL));
  cmd->callback([&ctx] { ctx.exit_code = RunSweep(a); });
}

}  // namespace ka::apps
