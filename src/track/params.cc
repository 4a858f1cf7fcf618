#include "track/params.h"

#include <cmath>
#include <limits>
#include <string>

namespace ka::track {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// "<key> must be in <range>, got <v>" when v is outside [lo, hi] or not finite
Status CheckRange(const char* key, double v, double lo, double hi) {
  if (std::isfinite(v) && v >= lo && v <= hi) return Status::Ok();
  return Status::Error(std::string(key) + " must be in [" + FormatDouble(lo) + ", " +
                       (std::isinf(hi) ? std::string("inf") : FormatDouble(hi)) + "], got " + FormatDouble(v));
}

// strictly positive and finite
Status CheckPositive(const char* key, double v) {
  if (std::isfinite(v) && v > 0) return Status::Ok();
  return Status::Error(std::string(key) + " must be > 0, got " + FormatDouble(v));
}

}  // namespace

Status EkfParams::Validate() const {
  KA_RETURN_IF_ERROR(CheckRange("ekf.p0", p0, 0, 1e6));
  KA_RETURN_IF_ERROR(CheckRange("ekf.process_noise_pos", process_noise_pos, 0, 1e6));
  KA_RETURN_IF_ERROR(CheckRange("ekf.process_noise_vel", process_noise_vel, 0, 1e6));
  KA_RETURN_IF_ERROR(CheckPositive("ekf.measurement_noise", measurement_noise));
  return Status::Ok();
}

Status RollingKfParams::Validate() const {
  KA_RETURN_IF_ERROR(CheckRange("rolling.decay_per_s", decay_per_s, 0, 100));
  KA_RETURN_IF_ERROR(CheckRange("rolling.accel_sigma_mps2", accel_sigma_mps2, 0, 1e3));
  KA_RETURN_IF_ERROR(CheckRange("rolling.odo_trans_noise_frac", odo_trans_noise_frac, 0, 10));
  KA_RETURN_IF_ERROR(CheckRange("rolling.odo_rot_noise_frac", odo_rot_noise_frac, 0, 10));
  KA_RETURN_IF_ERROR(CheckPositive("rolling.meas_sigma_floor_m", meas_sigma_floor_m));
  KA_RETURN_IF_ERROR(CheckPositive("rolling.init_vel_sigma_mps", init_vel_sigma_mps));
  KA_RETURN_IF_ERROR(CheckPositive("rolling.gate_chi2", gate_chi2));
  KA_RETURN_IF_ERROR(CheckRange("rolling.kick_sigma_mps", kick_sigma_mps, 0, 100));
  KA_RETURN_IF_ERROR(CheckRange("rolling.jump_distance_m", jump_distance_m, 0, 100));
  if (jump_confirm < 1 || jump_confirm > 100)
    return Status::Error("rolling.jump_confirm must be in [1, 100], got " + std::to_string(jump_confirm));
  KA_RETURN_IF_ERROR(CheckPositive("rolling.comm_sigma_floor_m", comm_sigma_floor_m));
  KA_RETURN_IF_ERROR(CheckPositive("rolling.comm_vel_sigma_mps", comm_vel_sigma_mps));
  return Status::Ok();
}

Status CommParams::Validate() const {
  KA_RETURN_IF_ERROR(CheckRange("comm.fallback_timeout_s", fallback_timeout_s, 0, 1e6));
  KA_RETURN_IF_ERROR(CheckRange("comm.max_heard_age_s", max_heard_age_s, 0, 1e6));
  KA_RETURN_IF_ERROR(CheckPositive("comm.heard_sigma_m", heard_sigma_m));
  return Status::Ok();
}

Status DivergenceParams::Validate() const {
  KA_RETURN_IF_ERROR(CheckPositive("divergence.max_position_m", max_position_m));
  KA_RETURN_IF_ERROR(CheckPositive("divergence.max_speed_mps", max_speed_mps));
  KA_RETURN_IF_ERROR(CheckPositive("divergence.max_pos_variance_m2", max_pos_variance_m2));
  KA_RETURN_IF_ERROR(CheckPositive("divergence.max_vel_variance_m2ps2", max_vel_variance_m2ps2));
  return Status::Ok();
}

Status TrackParams::Validate() const {
  KA_RETURN_IF_ERROR(ekf.Validate());
  KA_RETURN_IF_ERROR(rolling.Validate());
  KA_RETURN_IF_ERROR(comm.Validate());
  KA_RETURN_IF_ERROR(divergence.Validate());
  return Status::Ok();
}

void Describe(EkfParams& p, ParamRegistry& r) {
  r.Add("p0", &p.p0, "m^2", "every entry of the initial covariance P0 = p0*[[1,1],[1,1]] per axis",
        "paper Sec. III (P_0^x = P_0^y)", {0, 1e6});
  r.Add("process_noise_pos", &p.process_noise_pos, "m^2/cycle",
        "process-noise variance on position per cycle (the paper's R)", "paper Sec. III (R_0 = diag(0.01, 0.01))",
        {0, 1e6});
  r.Add("process_noise_vel", &p.process_noise_vel, "m^2/s^2/cycle",
        "process-noise variance on velocity per cycle (the paper's R)", "paper Sec. III (R_0 = diag(0.01, 0.01))",
        {0, 1e6});
  r.Add("measurement_noise", &p.measurement_noise, "m^2",
        "measurement-noise variance per axis (the paper's Q)", "paper Sec. III (Q_0 = 0.001)", {1e-12, 1e6});
}

void Describe(RollingKfParams& p, ParamRegistry& r) {
  r.Add("decay_per_s", &p.decay_per_s, "1/s", "rolling speed decay k of v' = -k v",
        "simspark-measured.md (Ball rolling on the ground)", {0, 100});
  r.Add("accel_sigma_mps2", &p.accel_sigma_mps2, "m/s^2", "white random acceleration of the ball model",
        "ours: the decay model is exact between contacts", {0, 1e3});
  r.Add("odo_trans_noise_frac", &p.odo_trans_noise_frac, "1",
        "odometry translation error sd as a fraction of the step", "ours: order of the walk's slip", {0, 10});
  r.Add("odo_rot_noise_frac", &p.odo_rot_noise_frac, "1", "odometry rotation error sd as a fraction of the turn",
        "ours: order of the walk's slip", {0, 10});
  r.Add("meas_sigma_floor_m", &p.meas_sigma_floor_m, "m", "lower bound of a camera measurement's sd",
        "tracking-facts.md §1 (calibration offset U(+-5 mm), sd 2.9 mm)", {1e-6, 10});
  r.Add("init_vel_sigma_mps", &p.init_vel_sigma_mps, "m/s", "velocity sd at the first sighting (velocity 0)",
        "ours: keepaway passes roll at 1-3 m/s", {1e-6, 100});
  r.Add("gate_chi2", &p.gate_chi2, "1", "gate on the squared Mahalanobis innovation", "chi^2(2) at 99.9 %",
        {1e-3, 1e9});
  r.Add("kick_sigma_mps", &p.kick_sigma_mps, "m/s",
        "velocity change a gated camera measurement may explain (kick model); 0 = off",
        "ours: 2011 kicks and keepaway passes roll at <= 3 m/s", {0, 100});
  r.Add("jump_distance_m", &p.jump_distance_m, "m", "a gated camera ball this far from the prediction re-initialises at once",
        "ours: SimSpark sends no false percepts; simspark-measured.md filter reset at 0.25 m", {0, 100});
  r.Add("jump_confirm", &p.jump_confirm, "measurements", "consecutive rejected measurements that re-initialise",
        "ours: one outlier is tolerated, two mean a kick", {1, 100});
  r.Add("comm_sigma_floor_m", &p.comm_sigma_floor_m, "m", "lower bound of the sd of a teammate's ball",
        "ours: two self-localisations, codec and delay", {1e-6, 100});
  r.Add("comm_vel_sigma_mps", &p.comm_vel_sigma_mps, "m/s", "sd of a teammate's ball velocity",
        "ours: a filtered velocity one message old", {1e-6, 100});
}

void Describe(CommParams& p, ParamRegistry& r) {
  r.Add("fallback_timeout_s", &p.fallback_timeout_s, "s",
        "use a heard ball as the percept when the own camera has not seen the ball for longer",
        "paper Sec. III (3000 ms)", {0, 1e6});
  r.Add("max_heard_age_s", &p.max_heard_age_s, "s", "ignore a heard ball state older than this",
        "ours: a rolling ball moves ~1 m in 1 s", {0, 1e6});
  r.Add("heard_sigma_m", &p.heard_sigma_m, "m", "sd given to a heard ball as a measurement",
        "ours: order of two self-localisation errors", {1e-6, 100});
}

void Describe(DivergenceParams& p, ParamRegistry& r) {
  r.Add("max_position_m", &p.max_position_m, "m", "reset when the ball is farther in the torso frame",
        "ours: 3x the 30 m field length", {1e-3, kInf});
  r.Add("max_speed_mps", &p.max_speed_mps, "m/s", "reset when the ball velocity is larger",
        "ours: 5x the strongest kick", {1e-3, kInf});
  r.Add("max_pos_variance_m2", &p.max_pos_variance_m2, "m^2", "reset when a position variance is larger",
        "ours: sd 32 m, the field length", {1e-9, kInf});
  r.Add("max_vel_variance_m2ps2", &p.max_vel_variance_m2ps2, "m^2/s^2", "reset when a velocity variance is larger",
        "ours: sd 100 m/s", {1e-9, kInf});
}

void Describe(TrackParams& p, ParamRegistry& r) {
  {
    ParamRegistry::Scope s(r, "ekf");
    Describe(p.ekf, r);
  }
  {
    ParamRegistry::Scope s(r, "rolling");
    Describe(p.rolling, r);
  }
  {
    ParamRegistry::Scope s(r, "comm");
    Describe(p.comm, r);
  }
  {
    ParamRegistry::Scope s(r, "divergence");
    Describe(p.divergence, r);
  }
}

}  // namespace ka::track
