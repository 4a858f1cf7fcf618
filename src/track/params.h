// Parameters of every ball tracker, the communication fallback and the
// divergence guard, with their defaults, units and sources in one place.
//
// Registered keys (Describe, no caller prefix): `ekf.*`, `rolling.*`,
// `comm.*`, `divergence.*`. Sources: "paper" is seed/paper.md Section III;
// reference files are under the shared reference/ folder; "ours" marks our
// own choice with its reason.
#pragma once

#include "core/params.h"
#include "core/status.h"

namespace ka::track {

// The paper's per-axis filter (Section III). The paper writes the process
// noise as R and the measurement noise as Q (the opposite of the usual
// letters); here they are named for what they are.
struct EkfParams {
  double p0 = 1e-4;                  // m^2 (m^2/s, m^2/s^2), each entry of P0 = p0*[[1,1],[1,1]] per axis; paper P_0^x = P_0^y
  double process_noise_pos = 0.01;   // m^2 per cycle, position entry of the process noise; paper R_0 = diag(0.01, 0.01) ("R")
  double process_noise_vel = 0.01;   // (m/s)^2 per cycle, velocity entry of the process noise; paper R_0 ("R")
  double measurement_noise = 0.001;  // m^2, variance of one position measurement per axis; paper Q_0 = 0.001 ("Q")
  Status Validate() const;
};

// The joint [x, y, vx, vy] filter with the real ball's rolling decay.
struct RollingKfParams {
  double decay_per_s = 1.0616;        // 1/s, rolling speed decay v' = -k v; simspark-measured.md "Ball rolling on the ground"
  double accel_sigma_mps2 = 0.2;      // m/s^2, white random acceleration (bumps, model error); ours: the model is exact between contacts
  double odo_trans_noise_frac = 0.1;  // 1, odometry translation error sd as a fraction of the step; ours: walk slip order
  double odo_rot_noise_frac = 0.1;    // 1, odometry rotation error sd as a fraction of the turn; ours: walk slip order
  double meas_sigma_floor_m = 0.003;  // m, lower bound of the measurement sd; calibration offset U(+-5 mm) sd 2.9 mm (tracking-facts.md §1)
  double init_vel_sigma_mps = 1.0;    // m/s, velocity sd at the first sighting (velocity assumed 0); ours: keepaway passes are 1-3 m/s
  double gate_chi2 = 13.82;           // 1, Mahalanobis gate on the squared innovation; chi^2(2) at 99.9 %
  double kick_sigma_mps = 3.0;        // m/s, velocity change a gated camera measurement may explain (kick model); ours: 2011 kicks and passes roll at <= 3 m/s; 0 = off
  double jump_distance_m = 0.3;       // m, a gated camera ball this far from the prediction re-initialises at once; SimSpark sends no false ball percepts; the real-server filter of simspark-measured.md reset at 0.25 m; 0 = off
  int jump_confirm = 2;               // measurements, consecutive rejected ones that re-initialise (a jump); ours: one outlier is tolerated
  double comm_sigma_floor_m = 0.15;   // m, lower bound of the sd of a teammate's ball; ours: two self-localisations + codec + delay
  double comm_vel_sigma_mps = 0.3;    // m/s, sd of a teammate's ball velocity; ours: a filtered velocity one message old
  Status Validate() const;
};

// The paper's communication fallback.
struct CommParams {
  double fallback_timeout_s = 3.0;  // s, own camera unseen longer than this: use a heard ball as the percept; paper Sec. III
  double max_heard_age_s = 1.0;     // s, a heard ball state older than this is ignored; ours: a rolling ball moves ~1 m in 1 s
  double heard_sigma_m = 0.1;       // m, sd given to a heard ball as a measurement; ours: order of two self-localisation errors
  Status Validate() const;
};

// The divergence guard shared by all trackers: beyond these the estimate is
// numerical trouble, not information; the tracker resets and counts it.
struct DivergenceParams {
  double max_position_m = 100.0;           // m, |ball| in the torso frame; ours: 3x the 30 m field length
  double max_speed_mps = 50.0;             // m/s, |ball velocity|; ours: 5x the strongest kick's speed (~10 m/s)
  double max_pos_variance_m2 = 1000.0;     // m^2, position variance per axis; ours: sd 32 m, the field length
  double max_vel_variance_m2ps2 = 1.0e4;   // (m/s)^2, velocity variance per axis; ours: sd 100 m/s
  Status Validate() const;
};

struct TrackParams {
  EkfParams ekf;                // the paper's filter
  RollingKfParams rolling;      // the decay-model joint filter
  CommParams comm;              // the communication fallback
  DivergenceParams divergence;  // the reset guard of every tracker
  Status Validate() const;
};

void Describe(EkfParams& p, ParamRegistry& r);
void Describe(RollingKfParams& p, ParamRegistry& r);
void Describe(CommParams& p, ParamRegistry& r);
void Describe(DivergenceParams& p, ParamRegistry& r);
// Registers every field under `ekf.`, `rolling.`, `comm.`, `divergence.`.
void Describe(TrackParams& p, ParamRegistry& r);

}  // namespace ka::track
