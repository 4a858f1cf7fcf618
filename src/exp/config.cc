#include "exp/config.h"

#include <algorithm>
#include <cmath>

#include <toml++/toml.h>

#include "core/io.h"

namespace ka::exp {

Status Config::Validate() const {
  KA_RETURN_IF_ERROR(sim.Validate());
  KA_RETURN_IF_ERROR(track.Validate());
  KA_RETURN_IF_ERROR(perception.Validate());
  KA_RETURN_IF_ERROR(localizer.Validate());
  KA_RETURN_IF_ERROR(skill.Validate());
  KA_RETURN_IF_ERROR(soccer.Validate());
  KA_RETURN_IF_ERROR(standing.Validate());
  KA_RETURN_IF_ERROR(simspark.Validate());
  KA_RETURN_IF_ERROR(motion.Validate());
  KA_RETURN_IF_ERROR(walk.Validate());
  KA_RETURN_IF_ERROR(fall.Validate());
  KA_RETURN_IF_ERROR(getup.Validate());
  KA_RETURN_IF_ERROR(kick.Validate());
  KA_RETURN_IF_ERROR(keepaway.Validate());
  // across sections: the keepaway region, its robots and the field
  KA_RETURN_IF_ERROR(keepaway::ValidateRegion(keepaway, sim.robot.body_radius_m));
  if (keepaway.region_length_m > sim.field.length_m || keepaway.region_width_m > sim.field.width_m)
    return Status::Error("keepaway region " + FormatDouble(keepaway.region_length_m) + " m x " +
                         FormatDouble(keepaway.region_width_m) + " m does not fit the field");
  return Status::Ok();
}

void Describe(Config& c, ParamRegistry& r) {
  sim::Describe(c.sim, r);
  track::Describe(c.track, r);
  agent::Describe(c.perception, r);
  agent::Describe(c.localizer, r);
  agent::Describe(c.skill, r);
  Describe(c.soccer, r);
  Describe(c.standing, r);
  keepaway::Describe(c.keepaway, r);
  Describe(c.learn, r);
  simspark::Describe(c.simspark, r);
  motion::Describe(c.motion, r);
  motion::Describe(c.walk, r);
  motion::Describe(c.fall, r);
  motion::Describe(c.getup, r);
  motion::Describe(c.kick, r);
}

// Flattens a TOML table into key=value assignments with dotted keys.
static Status Flatten(const toml::table& t, const std::string& prefix, std::vector<std::string>* out) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      KA_RETURN_IF_ERROR(Flatten(*sub, key, out));
    } else if (auto v = node.value<double>(); v && (node.is_floating_point() || node.is_integer())) {
      if (node.is_integer()) out->push_back(key + "=" + std::to_string(*node.value<long long>()));
      else out->push_back(key + "=" + FormatDouble(*v));
    } else if (auto b = node.value<bool>()) {
      out->push_back(key + "=" + (*b ? "true" : "false"));
    } else {
      return Status::Error("config: " + key + " must be a number or true/false");
    }
  }
  return Status::Ok();
}

Result<std::vector<std::string>> ApplyOverrides(Config& c, const std::string& toml_file,
                                                const std::vector<std::string>& sets) {
  ParamRegistry reg;
  Describe(c, reg);
  std::vector<std::string> applied;
  if (!toml_file.empty()) {
    auto text = ReadFile(toml_file);
    if (!text.ok()) return text.status();
    toml::table parsed;
    try {
      parsed = toml::parse(*text, toml_file);
    } catch (const toml::parse_error& e) {
      return Status::Error("config " + toml_file + ":" + std::to_string(e.source().begin.line) + ": " +
                           std::string(e.description()));
    }
    std::vector<std::string> assigns;
    KA_RETURN_IF_ERROR(Flatten(parsed, "", &assigns));
    for (const auto& a : assigns) {
      Status s = reg.SetAssignment(a);
      if (!s.ok()) return Status::Error("config " + toml_file + ": " + s.message());
      applied.push_back(a);
    }
  }
  for (const auto& a : sets) {
    KA_RETURN_IF_ERROR(reg.SetAssignment(a));
    applied.push_back(a);
  }
  KA_RETURN_IF_ERROR(c.Validate());
  return applied;
}

agent::WorldModel::Config MakeWorldModelConfig(const Config& c) {
  agent::WorldModel::Config w;
  w.perception = c.perception;
  w.localizer = c.localizer;
  w.camera = c.sim.camera;
  const auto& f = c.sim.field;
  w.field = agent::MakeFieldKnowledge(f.length_m, f.width_m, f.goal_width_m, f.goal_height_m);
  w.cycle_s = c.sim.timing.cycle_s;
  w.comm = c.track.comm;
  w.rolling_decay_per_s = c.sim.ball.rolling_decay_per_s;
  w.ball_radius_m = c.sim.ball.radius_m;
  // a uniform beam error of +-w has sd w / sqrt(3); a floor keeps the filter from certainty
  w.start_sd_xy_m = std::max(0.01, c.sim.robot.beam_noise_xy_m / std::sqrt(3.0));
  w.start_sd_theta_rad = std::max(0.01, c.sim.robot.beam_noise_rad / std::sqrt(3.0));
  return w;
}

}  // namespace ka::exp
