#include "sim/io/percept.h"

namespace ka::sim {

const char* LandmarkName(Landmark l) {
  static const char* kNames[] = {"F1L", "F2L", "F1R", "F2R", "G1L", "G2L", "G1R", "G2R"};
  return kNames[static_cast<int>(l)];
}

const char* BodyPartName(BodyPart p) {
  static const char* kNames[] = {"head", "rlowerarm", "llowerarm", "rfoot", "lfoot"};
  return kNames[static_cast<int>(p)];
}

}  // namespace ka::sim
