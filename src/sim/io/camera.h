// Nao camera kinematics shared by the simulator (with the true pose) and the
// agent (with its own estimate): where the camera is and how it is turned,
// relative to the walking frame (the ground projection of the torso: x
// forward, y left, z up, origin on the ground below the torso centre).
//
// Chain, as SimSpark's naoneckhead.rsg builds it: walking frame -> torso
// (height, IMU roll/pitch/yaw sway) -> neck yaw hj1 about the torso's z axis
// -> neck pitch hj2 about the lateral axis (positive looks up), anchored
// 0.005 m below the head centre -> head centre, where SimSpark's vision
// perceptor sits. The neck body (0.09 m above the torso) and the head
// (0.065 m above the neck) place the head centre; the pitch hinge turns the
// head about a point just below its centre, not about the neck.
#pragma once

#include "geometry/geometry.h"
#include "sim/io/percept.h"

namespace ka::sim {

struct CameraGeometry {
  double torso_height_m = 0.382;   // m, torso centre above ground when standing; head 0.537 m (simspark-measured.md) minus the offsets below
  double neck_offset_z_m = 0.09;   // m, neck (yaw hinge hj1) above torso centre (SimSpark naoneckhead.rsg $Neck_Z)
  double head_offset_z_m = 0.065;  // m, head centre above the neck (SimSpark naoneckhead.rsg $Head_Z)
  double pitch_axis_below_head_m = 0.005;  // m, pitch hinge hj2's anchor below the head centre (naoneckhead.rsg: anchor 0 0 -0.005)
};

// A rigid transform: rotation (as three orthonormal columns) and origin.
struct CameraPose {
  Vec3 origin;                 // camera position in the walking frame
  Vec3 fwd, left, up;          // camera axes in the walking frame
};

// Camera pose in the walking frame from torso orientation and neck angles.
CameraPose ComputeCameraPose(const CameraGeometry& g, const TorsoOrientation& torso, double neck_yaw_rad,
                             double neck_pitch_rad);

// The same camera on a lying torso: its centre `height_m` above the ground and `offset_m` from the
// walking frame's origin along the horizontal part of the torso's own up axis (a torso on its back
// lies behind where it stood, its up axis pointing back), rather than g.torso_height_m straight
// above the origin. A torso whose up axis is vertical is not moved sideways.
CameraPose ComputeLyingCameraPose(const CameraGeometry& g, const TorsoOrientation& torso, double neck_yaw_rad,
                                  double neck_pitch_rad, double offset_m, double height_m);

// A point in the walking frame seen from the camera: spherical coordinates
// relative to the camera axes (horizontal positive left, vertical positive up).
Spherical WalkToCamera(const CameraPose& cam, Vec3 p_walk);
// The inverse: a camera-frame spherical percept placed in the walking frame.
Vec3 CameraToWalk(const CameraPose& cam, const Spherical& s);

// The same percept placed by its distance alone, for a point whose height `z_m` above the ground is
// known (the ball's centre, a landmark): at the percept's horizontal bearing (through the camera
// pose), and at the horizontal distance that the measured distance leaves over the height
// difference from the camera. A tilt of the believed camera then moves the point across the line
// of sight only, not along it. Falls back to CameraToWalk where the ray is steeper than
// `max_steep` (the height difference over the horizontal distance), as for a ball at the feet.
Vec3 CameraToWalkAtHeight(const CameraPose& cam, const Spherical& s, double z_m, double max_steep);

// The same camera pose in the field frame, for a walking frame at `robot`
// (the simulator uses this with the true robot pose).
CameraPose ToField(const CameraPose& c, const Pose2& robot);

inline Spherical ToSpherical(const Polar& p) { return {p.distance_m, p.horizontal_rad, p.vertical_rad}; }

}  // namespace ka::sim
