// The robot's body on the real server: each server message read into the
// motion layer's BodySensors (radians, our torso frame), and the motion
// layer's hinge speeds written as effector messages.
#pragma once

#include <string>
#include <vector>

#include "motion/body.h"
#include "simspark/perceptors.h"

namespace ka::live {

// Updates `body` from one message: the hinges it reports (degrees to
// radians), GYR and ACC (SimSpark's torso frame x right, y forward into
// ours), the feet's contact and the time. What the message leaves out keeps
// its last value; a foot without FRP has no contact.
void ReadBody(const simspark::AgentMessage& m, motion::BodySensors* body);

// The effector message for every hinge's speed (rad/s, `hinges` order).
std::string HingeSpeedsMessage(const std::vector<motion::HingeRef>& hinges, const std::vector<double>& speeds);

}  // namespace ka::live
