// The sweep plan: parsing, checking, the cells and the shards.
#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include <toml++/toml.h>

#include "core/io.h"
#include "core/params.h"
#include "exp/sweep.h"
#include "keepaway/policy.h"
#include "track/factory.h"

namespace ka::exp {

namespace {

// A scalar TOML value as the text an override takes: integers as integers,
// other numbers in shortest round-trip form, booleans as true/false.
Result<std::string> ScalarText(const toml::node& node, const std::string& where) {
  if (node.is_integer()) return std::to_string(*node.value<long long>());
  if (node.is_floating_point()) return FormatDouble(*node.value<double>());
  if (node.is_boolean()) return std::string(*node.value<bool>() ? "true" : "false");
  return Status::Error(where + " must be a number or true/false");
}

// Flattens a table into dotted keys; `leaf` takes each non-table node.
template <typename Leaf>
Status FlattenTable(const toml::table& t, const std::string& prefix, Leaf&& leaf) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      KA_RETURN_IF_ERROR(FlattenTable(*sub, key, leaf));
    } else {
      KA_RETURN_IF_ERROR(leaf(key, node));
    }
  }
  return Status::Ok();
}

Result<long long> IntOption(const toml::node& n, const std::string& where, long long lo, long long hi) {
  if (!n.is_integer()) return Status::Error(where + " must be an integer");
  const long long v = *n.value<long long>();
  if (v < lo || v > hi)
    return Status::Error(where + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
                         std::to_string(v) + ")");
  return v;
}

Result<std::string> StringOption(const toml::node& n, const std::string& where, const std::vector<std::string>& allowed) {
  if (!n.is_string()) return Status::Error(where + " must be a string");
  const std::string v = *n.value<std::string>();
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string names;
    for (const auto& a : allowed) names += (names.empty() ? "" : ", ") + a;
    return Status::Error(where + ": unknown value '" + v + "' (one of: " + names + ")");
  }
  return v;
}

// A string or an array of strings, each one of `allowed` (empty: any).
Result<std::vector<std::string>> StringListOption(const toml::node& n, const std::string& where,
                                                  const std::vector<std::string>& allowed) {
  std::vector<std::string> out;
  auto one = [&](const toml::node& e) -> Status {
    if (allowed.empty()) {
      if (!e.is_string()) return Status::Error(where + " must hold strings");
      out.push_back(*e.value<std::string>());
      return Status::Ok();
    }
    auto v = StringOption(e, where, allowed);
    if (!v.ok()) return v.status();
    out.push_back(*v);
    return Status::Ok();
  };
  if (const auto* a = n.as_array()) {
    for (const auto& e : *a) KA_RETURN_IF_ERROR(one(e));
  } else {
    KA_RETURN_IF_ERROR(one(n));
  }
  if (out.empty()) return Status::Error(where + " is empty");
  return out;
}

// One option of a plan: reads its TOML value into the command's option struct.
using OptionReader = std::function<Status(const toml::node&, const std::string& where)>;

template <typename T, typename Parse>
OptionReader Into(T* field, Parse parse) {
  return [=](const toml::node& n, const std::string& w) -> Status {
    auto v = parse(n, w);
    if (!v.ok()) return v.status();
    *field = static_cast<T>(*v);
    return Status::Ok();
  };
}
OptionReader IntInto(int* field, long long lo, long long hi) {
  return Into(field, [=](const toml::node& n, const std::string& w) { return IntOption(n, w, lo, hi); });
}
OptionReader StringInto(std::string* field, std::vector<std::string> allowed) {
  return Into(field, [=](const toml::node& n, const std::string& w) { return StringOption(n, w, allowed); });
}
OptionReader StringsInto(std::vector<std::string>* field, std::vector<std::string> allowed) {
  return Into(field, [=](const toml::node& n, const std::string& w) { return StringListOption(n, w, allowed); });
}
OptionReader HoursInto(double* field) {
  return Into(field, [](const toml::node& n, const std::string& w) -> Result<double> {
    const auto h = n.value<double>();
    if (!h || !(n.is_integer() || n.is_floating_point()) || !(*h > 0) || *h > 1e6)
      return Status::Error(w + " must be a number of hours in (0, 1e6]");
    return *h;
  });
}

// The options of a plan's command, by the command's own option names.
std::map<std::string, OptionReader> OptionReaders(SweepPlan* p) {
  const std::vector<std::string> trackers = track::TrackerNames();
  if (p->command == "track")
    return {{"runs", IntInto(&p->track.runs, 1, 100000)},
            {"scenario", StringInto(&p->track.scenario, {"soccer", "standing"})},
            {"control", StringInto(&p->track.control_tracker, trackers)}};
  if (p->command == "baselines")
    return {{"episodes", IntInto(&p->baselines.episodes, 1, 10000000)},
            {"behaviors", StringsInto(&p->baselines.behaviors, {})},
            {"trackers", StringsInto(&p->baselines.trackers, trackers)},
            {"taker-tracker", StringInto(&p->baselines.taker_tracker, trackers)}};
  return {{"hours", HoursInto(&p->learn.hours)},
          {"tracker", StringsInto(&p->learn.trackers, trackers)},
          {"learner", StringInto(&p->learn.learner, {"sarsa", "true-online-sarsa"})},
          {"baseline-episodes", IntInto(&p->learn.baseline_episodes, 0, 1000000)},
          {"taker-tracker", StringInto(&p->learn.taker_tracker, trackers)}};
}

// Reads [options] into the command's option struct and the canonical record.
Status ReadOptions(const toml::table* t, const std::string& where, SweepPlan* p) {
  const auto readers = OptionReaders(p);
  std::string names;
  for (const auto& [k, r] : readers) names += (names.empty() ? "" : ", ") + k;
  static const toml::table kNone;
  for (const auto& [k, node] : t ? *t : kNone) {
    const std::string key(k.str());
    const auto it = readers.find(key);
    if (it == readers.end())
      return Status::Error(where + ": options." + key + " is not an option of a " + p->command + " sweep (options: " +
                           names + "; the seeds are the plan's, threads are --threads)");
    KA_RETURN_IF_ERROR(it->second(node, where + ": options." + key));
  }
  // every cell is one root seed, run on one thread (threads change no result)
  p->track.seeds = 1;
  p->track.threads = 1;
  p->baselines.threads = 1;
  p->learn.seeds = 1;
  p->learn.threads = 1;
  // the canonical record of the options in force
  if (p->command == "track") {
    p->options = {{"runs", p->track.runs}, {"scenario", p->track.scenario}, {"control", p->track.control_tracker}};
  } else if (p->command == "baselines") {
    p->options = {{"episodes", p->baselines.episodes},
                  {"behaviors", p->baselines.behaviors},
                  {"trackers", p->baselines.trackers},
                  {"taker-tracker", p->baselines.taker_tracker}};
  } else {
    p->options = {{"hours", p->learn.hours},
                  {"tracker", p->learn.trackers},
                  {"learner", p->learn.learner},
                  {"baseline-episodes", p->learn.baseline_episodes},
                  {"taker-tracker", p->learn.taker_tracker}};
  }
  return Status::Ok();
}

bool Has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// The headline numbers of a command's summary.json, as dotted paths.
std::vector<std::string> Headlines(const SweepPlan& p) {
  std::vector<std::string> h;
  if (p.command == "track") {
    for (const char* a : {"x", "y"})
      for (const char* k : {"improvement_pct", "naive_m", "ekf_m"}) h.push_back(std::string("table1.") + a + "." + k);
  } else if (p.command == "baselines") {
    const auto& t = p.baselines.trackers;
    const bool paired = Has(t, "naive") && Has(t, "ekf");
    for (const auto& b : p.baselines.behaviors) {
      if (paired) h.push_back("table2." + b + ".improvement_pct");
      for (const auto& tr : t) h.push_back("table2." + b + "." + tr + ".mean_s");
    }
  } else {
    for (const auto& tr : p.learn.trackers) h.push_back("curves." + tr + ".final_mean_s");
    for (const auto& tr : p.learn.trackers) h.push_back("curves." + tr + ".start_mean_s");
  }
  return h;
}

// Reads the grid (every combination; keys in alphabetical order, the first
// varying slowest) or the list (its keys, alphabetical, are the swept ones).
Status ReadConfigurations(const toml::table& root, const std::string& name, SweepPlan* p) {
  const toml::node* grid = root.get("grid");
  const toml::node* list = root.get("configs");
  if (grid && list) return Status::Error(name + ": give either [grid] or [[configs]], not both");
  if (!grid && !list) return Status::Error(name + ": no [grid] and no [[configs]]: nothing to sweep");
  std::vector<std::vector<std::pair<std::string, std::string>>> configs;
  if (grid) {
    p->grid = true;
    const auto* t = grid->as_table();
    if (!t) return Status::Error(name + ": grid must be a table of key = [values]");
    std::vector<std::pair<std::string, std::vector<std::string>>> axes;
    KA_RETURN_IF_ERROR(FlattenTable(*t, "", [&](const std::string& key, const toml::node& n) -> Status {
      const auto* a = n.as_array();
      const std::string w = name + ": grid." + key;
      if (!a) return Status::Error(w + " must be a list of values");
      if (a->empty()) return Status::Error(w + " is an empty list: the grid has no configuration");
      std::vector<std::string> values;
      for (const auto& e : *a) {
        auto v = ScalarText(e, w + "'s values");
        if (!v.ok()) return v.status();
        if (Has(values, *v)) return Status::Error(w + " lists " + *v + " twice");
        values.push_back(*v);
      }
      axes.emplace_back(key, std::move(values));
      return Status::Ok();
    }));
    if (axes.empty()) return Status::Error(name + ": the grid is empty");
    // alphabetical by the whole key (TOML tables keep no order)
    std::sort(axes.begin(), axes.end());
    // the cartesian product, the first axis slowest
    configs.emplace_back();
    for (const auto& [key, values] : axes) {
      p->swept.push_back(key);
      std::vector<std::vector<std::pair<std::string, std::string>>> next;
      for (const auto& c : configs)
        for (const auto& v : values) {
          next.push_back(c);
          next.back().emplace_back(key, v);
        }
      configs = std::move(next);
    }
  } else {
    p->grid = false;
    const auto* a = list->as_array();
    if (!a) return Status::Error(name + ": configs must be a list of tables ([[configs]])");
    if (a->empty()) return Status::Error(name + ": configs is empty: nothing to sweep");
    std::set<std::string> keys;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto* t = (*a)[i].as_table();
      const std::string w = name + ": configs[" + std::to_string(i) + "]";
      if (!t) return Status::Error(w + " must be a table of key = value");
      std::vector<std::pair<std::string, std::string>> c;
      KA_RETURN_IF_ERROR(FlattenTable(*t, "", [&](const std::string& key, const toml::node& n) -> Status {
        auto v = ScalarText(n, w + "." + key);
        if (!v.ok()) return v.status();
        c.emplace_back(key, *v);
        keys.insert(key);
        return Status::Ok();
      }));
      std::sort(c.begin(), c.end());
      for (std::size_t j = 0; j < configs.size(); ++j)
        if (configs[j] == c)
          return Status::Error(w + " repeats configs[" + std::to_string(j) + "]");
      configs.push_back(std::move(c));
    }
    p->swept.assign(keys.begin(), keys.end());
  }
  if (configs.size() > 100000) return Status::Error(name + ": more than 100000 configurations");
  const std::size_t width = std::max<std::size_t>(2, std::to_string(configs.size() - 1).size());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::string digits = std::to_string(i);
    std::string id = "c";
    id.append(width - digits.size(), '0');
    id += digits;
    p->configurations.push_back({id, std::move(configs[i])});
  }
  return Status::Ok();
}

// Every configuration applied to the defaults and checked, with what the
// command checks of its options against the configuration.
Status CheckConfigurations(const SweepPlan& p, const std::string& name) {
  for (int c = 0; c < static_cast<int>(p.configurations.size()); ++c) {
    Config config;
    auto applied = ApplyOverrides(config, "", ConfigurationOverrides(p, c));
    const std::string w = name + ": configuration " + p.configurations[static_cast<std::size_t>(c)].id + ": ";
    if (!applied.ok()) return Status::Error(w + applied.status().message());
    if (p.command == "baselines")
      for (const auto& b : p.baselines.behaviors) {
        auto policy = keepaway::MakeBaselinePolicy(b, config.keepaway.keepers, config.keepaway.takers);
        if (!policy.ok()) return Status::Error(w + "options.behaviors: " + policy.status().message());
      }
  }
  return Status::Ok();
}

}  // namespace

std::vector<std::string> ConfigurationOverrides(const SweepPlan& plan, int c) {
  std::vector<std::string> o = plan.fixed;
  for (const auto& [k, v] : plan.configurations[static_cast<std::size_t>(c)].values) o.push_back(k + "=" + v);
  return o;
}

Result<SweepPlan> ParseSweepPlan(std::string_view toml_text, const std::string& name,
                                 const std::vector<std::string>& extra_fixed) {
  toml::table root;
  try {
    root = toml::parse(toml_text, name);
  } catch (const toml::parse_error& e) {
    return Status::Error(name + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  for (const auto& [k, node] : root) {
    static const std::vector<std::string> kKeys = {"command", "seeds", "options", "set", "grid", "configs", "plot"};
    if (!Has(kKeys, std::string(k.str())))
      return Status::Error(name + ": unknown key '" + std::string(k.str()) +
                           "' (keys: command, seeds, options, set, grid, configs, plot)");
  }
  SweepPlan p;
  // the command
  const auto command = root["command"].value<std::string>();
  if (!command) return Status::Error(name + ": command = \"track\", \"baselines\" or \"learn\" is missing");
  if (*command != "track" && *command != "baselines" && *command != "learn")
    return Status::Error(name + ": command '" + *command + "' cannot be swept (track, baselines or learn)");
  p.command = *command;
  // its fixed options
  const toml::node* options = root.get("options");
  if (options && !options->is_table()) return Status::Error(name + ": options must be a table");
  KA_RETURN_IF_ERROR(ReadOptions(options ? options->as_table() : nullptr, name, &p));
  // the seeds
  const auto* seeds = root["seeds"].as_array();
  if (!seeds) return Status::Error(name + ": seeds = [root seeds] is missing");
  if (seeds->empty()) return Status::Error(name + ": seeds is empty");
  for (const auto& s : *seeds) {
    if (!s.is_integer() || *s.value<long long>() < 0) return Status::Error(name + ": seeds must be integers >= 0");
    const auto v = static_cast<std::uint64_t>(*s.value<long long>());
    if (std::find(p.seeds.begin(), p.seeds.end(), v) != p.seeds.end())
      return Status::Error(name + ": seed " + std::to_string(v) + " is listed twice");
    p.seeds.push_back(v);
  }
  // the fixed overrides: [set], then the command line's
  if (const toml::node* set = root.get("set")) {
    if (!set->is_table()) return Status::Error(name + ": set must be a table of key = value");
    KA_RETURN_IF_ERROR(FlattenTable(*set->as_table(), "", [&](const std::string& key, const toml::node& n) -> Status {
      auto v = ScalarText(n, name + ": set." + key);
      if (!v.ok()) return v.status();
      p.fixed.push_back(key + "=" + *v);
      return Status::Ok();
    }));
  }
  p.fixed.insert(p.fixed.end(), extra_fixed.begin(), extra_fixed.end());
  // what varies
  KA_RETURN_IF_ERROR(ReadConfigurations(root, name, &p));
  if (p.configurations.size() * p.seeds.size() > 1000000) return Status::Error(name + ": more than a million cells");
  KA_RETURN_IF_ERROR(CheckConfigurations(p, name));
  // the headline numbers and the plotted ones
  p.headlines = Headlines(p);
  if (const toml::node* plot = root.get("plot")) {
    auto v = StringListOption(*plot, name + ": plot", p.headlines);
    if (!v.ok()) return v.status();
    p.plot = *v;
  } else {
    p.plot = {p.headlines.front()};
  }
  return p;
}

Result<SweepPlan> LoadSweepPlan(const std::string& path, const std::vector<std::string>& extra_fixed) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  return ParseSweepPlan(*text, path, extra_fixed);
}

nlohmann::json SweepPlanJson(const SweepPlan& p) {
  nlohmann::json j;
  j["command"] = p.command;
  j["options"] = p.options;
  j["fixed"] = p.fixed;
  j["grid"] = p.grid;
  j["swept"] = p.swept;
  j["seeds"] = p.seeds;
  for (const auto& c : p.configurations) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [k, v] : c.values) values[k] = v;
    j["configurations"].push_back({{"id", c.id}, {"values", values}});
  }
  j["headlines"] = p.headlines;
  j["plot"] = p.plot;
  return j;
}

std::vector<SweepCell> SweepCells(const SweepPlan& plan) {
  std::vector<SweepCell> cells;
  for (int c = 0; c < static_cast<int>(plan.configurations.size()); ++c)
    for (const auto seed : plan.seeds) {
      SweepCell cell;
      cell.index = static_cast<int>(cells.size());
      cell.configuration = c;
      cell.seed = seed;
      cell.id = plan.configurations[static_cast<std::size_t>(c)].id + "-s" + std::to_string(seed);
      cells.push_back(cell);
    }
  return cells;
}

Result<SweepShard> ParseSweepShard(std::string_view spec) {
  const auto slash = spec.find('/');
  long long i = 0, n = 0;
  const std::string s(spec);
  if (slash == std::string_view::npos || !ParseInt(spec.substr(0, slash), &i) || !ParseInt(spec.substr(slash + 1), &n))
    return Status::Error("--shard " + s + ": expected I/N, e.g. 2/8");
  if (n < 1 || n > 1000000) return Status::Error("--shard " + s + ": N must be in [1, 1000000]");
  if (i < 1 || i > n) return Status::Error("--shard " + s + ": I must be in [1, N] (shards are numbered from 1)");
  return SweepShard{static_cast<int>(i), static_cast<int>(n)};
}

}  // namespace ka::exp
