// The sweep's merge: sweep.csv, summary.json and the plot, from the cells'
// markers in plan order (so nothing in them depends on who ran the cells).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "core/io.h"
#include "core/params.h"
#include "exp/plot.h"
#include "exp/stats.h"
#include "exp/sweep.h"
#include "exp/track_output.h"

namespace ka::exp {

namespace fs = std::filesystem;

namespace {

// A swept value as JSON: a number, or true/false.
nlohmann::json ValueJson(const std::string& text) {
  double v = 0;
  if (ParseDouble(text, &v)) return v;
  return text == "true";
}

const std::string* FindValue(const SweepConfiguration& c, const std::string& key) {
  for (const auto& [k, v] : c.values)
    if (k == key) return &v;
  return nullptr;
}

// Mean, CI and range of the numbers among `xs` (nulls left out).
nlohmann::json StatsJson(const std::vector<nlohmann::json>& xs) {
  std::vector<double> v;
  for (const auto& x : xs)
    if (x.is_number()) v.push_back(x.get<double>());
  const Spread s = SpreadOf(v);
  const bool any = !v.empty(), several = v.size() > 1;
  return {{"n", v.size()},
          {"mean", OrNull(any, s.mean_ci.mean)},
          {"ci95", OrNull(several, s.mean_ci.ci95)},
          {"sd", OrNull(several, s.mean_ci.sd)},
          {"min", OrNull(any, s.min)},
          {"max", OrNull(any, s.max)}};
}

// The x axis of the plot: the first swept key's values when every
// configuration has a number there (log10 of it when they span a decade
// or more), else the configuration's index.
struct Axis {
  std::vector<double> x;  // per configuration
  std::string label;
};
Axis PlotAxis(const SweepPlan& plan) {
  Axis a;
  const std::size_t n = plan.configurations.size();
  bool numeric = !plan.swept.empty() && (plan.grid ? plan.swept.size() <= 2 : plan.swept.size() == 1);
  std::vector<double> v(n, 0);
  for (std::size_t i = 0; numeric && i < n; ++i) {
    const std::string* t = FindValue(plan.configurations[i], plan.swept[0]);
    numeric = t && ParseDouble(*t, &v[i]);
  }
  if (!numeric) {
    for (std::size_t i = 0; i < n; ++i) a.x.push_back(static_cast<double>(i));
    a.label = "configuration (index; see sweep.csv)";
    return a;
  }
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  if (*lo > 0 && *hi >= 10 * *lo) {
    for (double x : v) a.x.push_back(std::log10(x));
    a.label = "log10 " + plan.swept[0];
  } else {
    a.x = v;
    a.label = plan.swept[0];
  }
  return a;
}

// The paper's value of a headline (Tables I and II), drawn as a reference line.
std::optional<double> PaperValue(const std::string& h) {
  using P = PaperTable1;
  const std::vector<std::pair<std::string, double>> t1 = {
      {"table1.x.improvement_pct", P::kImprX}, {"table1.x.naive_m", P::kNaiveX}, {"table1.x.ekf_m", P::kEkfX},
      {"table1.y.improvement_pct", P::kImprY}, {"table1.y.naive_m", P::kNaiveY}, {"table1.y.ekf_m", P::kEkfY}};
  for (const auto& [k, v] : t1)
    if (k == h) return v;
  for (const auto& r : PaperTable2Rows()) {
    const std::string b = "table2." + r.behavior + ".";
    if (h == b + "improvement_pct") return r.improvement_pct;
    if (h == b + "naive.mean_s") return r.naive_s;
    if (h == b + "ekf.mean_s") return r.ekf_s;
  }
  return std::nullopt;
}

// Text for gnuplot's enhanced mode, which reads '_' as a subscript.
std::string Plain(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_') out += '\\';
    out += c;
  }
  return out;
}

// sweep.png and its data: one panel per plotted headline; with a second
// swept key, one line per value of it, else the mean and its 95 % CI band.
Status DrawSweep(const SweepPlan& plan, const std::vector<nlohmann::json>& stats, const std::string& dir) {
  const Axis axis = PlotAxis(plan);
  const bool two = plan.grid && plan.swept.size() == 2 && axis.label.rfind("configuration", 0) != 0;
  // the rows: distinct x in increasing order; the series: values of the second key in plan order
  std::vector<double> xs = axis.x;
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<std::string> series;
  if (two)
    for (const auto& c : plan.configurations) {
      const std::string* v = FindValue(c, plan.swept[1]);
      if (v && std::find(series.begin(), series.end(), *v) == series.end()) series.push_back(*v);
    }
  const std::size_t per = two ? series.size() : 3;  // columns per panel
  std::vector<std::vector<std::string>> cells(xs.size(), std::vector<std::string>(plan.plot.size() * per));
  for (std::size_t c = 0; c < plan.configurations.size(); ++c) {
    const std::size_t row = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), axis.x[c]) - xs.begin());
    for (std::size_t k = 0; k < plan.plot.size(); ++k) {
      const nlohmann::json& s = stats[c][plan.plot[k]];
      if (!s["mean"].is_number()) continue;
      const double m = s["mean"].get<double>(), ci = s["ci95"].is_number() ? s["ci95"].get<double>() : 0;
      if (two) {
        const std::string* v = FindValue(plan.configurations[c], plan.swept[1]);
        const auto j = static_cast<std::size_t>(std::find(series.begin(), series.end(), *v) - series.begin());
        cells[row][k * per + j] = FormatDouble(m);
      } else {
        cells[row][k * per] = FormatDouble(m);
        cells[row][k * per + 1] = FormatDouble(m - ci);
        cells[row][k * per + 2] = FormatDouble(m + ci);
      }
    }
  }
  CsvBuilder csv;
  csv.Field("x");
  for (const auto& h : plan.plot) {
    if (two) {
      for (const auto& v : series) csv.Field(h + " @ " + plan.swept[1] + "=" + v);
    } else {
      csv.Field(h + " mean").Field(h + " ci95 low").Field(h + " ci95 high");
    }
  }
  csv.EndRow();
  for (std::size_t r = 0; r < xs.size(); ++r) {
    csv.Field(xs[r]);
    for (const auto& f : cells[r]) {
      if (f.empty()) csv.Empty();
      else csv.Field(std::string_view(f));
    }
    csv.EndRow();
  }
  const std::string data = (fs::path(dir) / "sweep_plot.csv").string();
  KA_RETURN_IF_ERROR(WriteFileAtomic(data, csv.text()));
  if (!GnuplotAvailable()) return Status::Ok();
  Figure f;
  f.png_path = (fs::path(dir) / "sweep.png").string();
  f.data_path = data;
  f.height_px = 120 + 330 * static_cast<int>(plan.plot.size());
  for (std::size_t k = 0; k < plan.plot.size(); ++k) {
    Panel p;
    p.title = Plain(plan.plot[k] + " (" + plan.command + "), " + (two ? "mean" : "mean and 95 % CI") + " over " +
                    std::to_string(plan.seeds.size()) + " seeds");
    p.xlabel = Plain(axis.label);
    p.ylabel = Plain(plan.plot[k]);
    if (two) {
      for (std::size_t j = 0; j < series.size(); ++j)
        p.lines.push_back({Plain(plan.swept[1] + " = " + series[j]), static_cast<int>(2 + k * per + j), "linespoints", "", 1.5});
    } else {
      p.errorband = true;
      p.lines.push_back({"mean", static_cast<int>(2 + k * per), "linespoints", "#1f77b4", 1.5});
    }
    if (const auto paper = PaperValue(plan.plot[k])) p.hlines.emplace_back("the paper", *paper);
    f.panels.push_back(p);
  }
  return DrawFigure(f);
}

}  // namespace

Result<nlohmann::json> MergeSweep(const SweepPlan& plan, const std::string& dir) {
  const std::vector<SweepCell> cells = SweepCells(plan);
  // every cell must be done, and made by one build
  const std::vector<SweepCell> missing = MissingSweepCells(plan, dir);
  if (!missing.empty())
    return Status::Error(std::to_string(missing.size()) + " of " + std::to_string(cells.size()) +
                         " cells are not done (first: " + missing.front().id +
                         "); run the missing shards, or the sweep without --merge, first");
  std::vector<nlohmann::json> markers;
  for (const auto& cell : cells) {
    auto path = (fs::path(dir) / "cells" / cell.id / "cell.json").string();
    auto text = ReadFile(path);
    if (!text.ok()) return text.status();
    markers.push_back(nlohmann::json::parse(*text, nullptr, false));
    const auto& m = markers.back();
    const auto& first = markers.front();
    if (m["version"] != first["version"] || m["revision"] != first["revision"] ||
        m["source_modified"] != first["source_modified"])
      return Status::Error("cells " + cells.front().id + " and " + cell.id +
                           " were made by different builds (rerun one of them with this build)");
  }
  // sweep.csv: one row per cell
  CsvBuilder csv;
  csv.Field("configuration");
  for (const auto& k : plan.swept) csv.Field(k);
  csv.Field("seed");
  for (const auto& h : plan.headlines) csv.Field(h);
  csv.EndRow();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const SweepConfiguration& c = plan.configurations[static_cast<std::size_t>(cells[i].configuration)];
    csv.Field(c.id);
    for (const auto& k : plan.swept) {
      const std::string* v = FindValue(c, k);
      if (v) csv.Field(*v);
      else csv.Empty();
    }
    csv.Field(std::to_string(cells[i].seed));
    for (const auto& h : plan.headlines) {
      const nlohmann::json& v = markers[i]["headlines"][h];
      if (v.is_number()) csv.Field(v.get<double>());
      else csv.Empty();
    }
    csv.EndRow();
  }
  // summary.json: per configuration, every headline's mean and CI over its seeds
  nlohmann::json j;
  j["version"] = markers.front()["version"];
  j["revision"] = markers.front()["revision"];
  j["source_modified"] = markers.front()["source_modified"];
  j["command"] = "sweep";
  j["plan"] = SweepPlanJson(plan);  // the command, its options, the fixed overrides, the configurations
  j["cells"] = cells.size();
  j["seeds"] = plan.seeds;
  j["swept"] = plan.swept;
  j["headlines"] = plan.headlines;
  std::vector<nlohmann::json> stats;
  for (std::size_t c = 0; c < plan.configurations.size(); ++c) {
    const SweepConfiguration& conf = plan.configurations[c];
    nlohmann::json cj;
    cj["id"] = conf.id;
    cj["values"] = nlohmann::json::object();
    for (const auto& [k, v] : conf.values) cj["values"][k] = ValueJson(v);
    cj["cells"] = plan.seeds.size();
    cj["seeds"] = plan.seeds;
    for (const auto& h : plan.headlines) {
      std::vector<nlohmann::json> xs;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i].configuration == static_cast<int>(c)) xs.push_back(markers[i]["headlines"][h]);
      cj["headlines"][h] = StatsJson(xs);
    }
    stats.push_back(cj["headlines"]);
    j["configurations"].push_back(cj);
  }
  KA_RETURN_IF_ERROR(WriteFileAtomic((fs::path(dir) / "sweep.csv").string(), csv.text()));
  KA_RETURN_IF_ERROR(WriteFileAtomic((fs::path(dir) / "summary.json").string(), j.dump(2) + "\n"));
  KA_RETURN_IF_ERROR(DrawSweep(plan, stats, dir));
  // what killed runs left behind
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "cells", ec))
    if (e.path().filename().string().rfind(".tmp-", 0) == 0) fs::remove_all(e.path(), ec);
  return j;
}

std::string FormatSweepTable(const SweepPlan& plan, const nlohmann::json& summary) {
  std::string out = "sweep of " + plan.command + ": " + std::to_string(plan.configurations.size()) +
                    " configurations x " + std::to_string(plan.seeds.size()) + " seeds\n";
  // a column per swept key (its last part) and per plotted headline
  auto tail = [](const std::string& k) { return k.substr(k.rfind('.') == std::string::npos ? 0 : k.rfind('.') + 1); };
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-8s", "config");
  out += buf;
  for (const auto& k : plan.swept) {
    std::snprintf(buf, sizeof buf, " %18s", tail(k).c_str());
    out += buf;
  }
  for (const auto& h : plan.plot) {
    std::snprintf(buf, sizeof buf, " %28s", h.c_str());
    out += buf;
  }
  out += "\n";
  for (const auto& c : summary["configurations"]) {
    std::snprintf(buf, sizeof buf, "%-8s", c["id"].get<std::string>().c_str());
    out += buf;
    for (const auto& k : plan.swept) {
      const std::string v = c["values"].contains(k) ? c["values"][k].dump() : "-";
      std::snprintf(buf, sizeof buf, " %18s", v.c_str());
      out += buf;
    }
    for (const auto& h : plan.plot) {
      const auto& s = c["headlines"][h];
      if (!s["mean"].is_number()) std::snprintf(buf, sizeof buf, " %28s", "-");
      else if (!s["ci95"].is_number()) std::snprintf(buf, sizeof buf, " %28.4g", s["mean"].get<double>());
      else std::snprintf(buf, sizeof buf, " %18.4g +- %-6.3g", s["mean"].get<double>(), s["ci95"].get<double>());
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace ka::exp
