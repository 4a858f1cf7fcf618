// `keepaway3d view`: a self-contained replay page from a monitor log.
#include <cstdio>
#include <filesystem>

#include "apps/commands.h"
#include "core/gzip.h"
#include "core/io.h"
#include "simspark/monitor_log.h"
#include "viewer/page.h"
#include "viewer/replay.h"

namespace ka::apps {

namespace {

// Reads, decodes and checks everything before the page is written.
Result<std::string> MakePage(const std::string& log_path, std::string beliefs_path, bool beliefs_given) {
  auto text = ReadFileMaybeGzip(log_path);
  if (!text.ok()) return text.status();
  auto replay = viewer::DecodeMonitorLog(*text);
  if (!replay.ok()) return Status::Error(log_path + ": " + replay.status().message());
  // the beliefs: as given, or the file written beside the log
  std::error_code ec;
  if (!beliefs_given && !std::filesystem::is_regular_file(beliefs_path, ec)) beliefs_path.clear();
  std::optional<viewer::Beliefs> beliefs;
  if (!beliefs_path.empty()) {
    auto btext = ReadFileMaybeGzip(beliefs_path);
    if (!btext.ok()) return btext.status();
    auto b = viewer::ReadBeliefs(*btext, *replay);
    if (!b.ok()) return Status::Error(beliefs_path + ": " + b.status().message());
    beliefs = std::move(b).value();
  }
  const std::string title = std::filesystem::path(log_path).filename().string();
  return viewer::MakeReplayPage(*replay, beliefs ? &*beliefs : nullptr, title);
}

}  // namespace

void RegisterView(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("view", "a self-contained replay page (HTML, offline) from a monitor log: the embedded "
                                         "simulator's --monitor-log or a real server's");
  static std::string log_path, beliefs_path, out = "replay.html";
  cmd->add_option("LOG", log_path, "monitor log, one message per line (.gz read as gzip)")->required();
  cmd->add_option("--beliefs", beliefs_path,
                  "beliefs file of the log (default: the one written beside it, if there is one)");
  cmd->add_option("--out", out, "the page to write")->capture_default_str();
  cmd->callback([&ctx] {
    const bool given = !beliefs_path.empty();
    auto page = MakePage(log_path, given ? beliefs_path : simspark::BeliefsPath(log_path), given);
    if (!page.ok()) {
      ctx.exit_code = BadInput(page.status());
      return;
    }
    if (Status s = WriteFileAtomic(out, *page); !s.ok()) {
      ctx.exit_code = BadInput(s);
      return;
    }
    std::printf("replay page %s (%.2f MB)\n", out.c_str(), static_cast<double>(page->size()) / 1e6);
  });
}

}  // namespace ka::apps
