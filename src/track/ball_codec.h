// A ball state for the say/hear channel: SimSpark passes at most 20
// characters from 0x21-0x7E except '(' and ')' (simspark-facts.md §2.3), and
// its S-expression parser cuts a message at a quote ('"', '\'') or a
// backslash (simspark::ValidateSay); the 89 others are the symbols. The
// message is 17 characters:
//
//   [tag][x:3][y:3][vx:3][vy:3][cycle:3][check]
//
// tag 'B' = a valid ball, 'N' = the sender has no ball (the fields are then
// 0 and only the cycle is meaningful). Each field is an unsigned integer in
// 3 base-89 digits (most significant first; digit d is the d-th symbol in
// ascending ASCII order). check is a weighted sum of all preceding digits
// modulo 89.
//
// Quantisation: x, y in [-16, 16] m with steps of 0.1 mm (error <= 0.05 mm);
// vx, vy in [-10, 10] m/s with steps of 0.1 mm/s (<= 0.05 mm/s); values
// beyond the range are clamped to it. The cycle is the sender's simulation
// cycle of the estimate modulo 89^3 = 704969 (3.9 h at 50 Hz).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/status.h"
#include "geometry/geometry.h"

namespace ka::track {

// A ball state in the global (field) frame, as one robot tells the others.
struct CommBall {
  bool valid = false;            // the sender has a ball estimate
  Vec2 pos_m;                    // global position, clamped to +-16 m
  Vec2 vel_mps;                  // global velocity, clamped to +-10 m/s
  std::int64_t cycle = 0;        // sender's cycle of the estimate (sent modulo kCycleModulus)
};

inline constexpr int kCommBallChars = 17;
inline constexpr std::int64_t kCycleModulus = 89LL * 89 * 89;
inline constexpr double kCommPosRangeM = 16.0;
inline constexpr double kCommVelRangeMps = 10.0;
inline constexpr double kCommPosStepM = 1e-4;
inline constexpr double kCommVelStepMps = 1e-4;

// Whether `c` is one of the codec's symbols: one SimSpark's say effector and parser pass intact.
bool IsSayChar(char c);

// The message; an error when a field is not finite.
Result<std::string> EncodeBall(const CommBall& b);

// The ball back; refuses a wrong length or tag, an illegal character, a
// field out of its range and a checksum mismatch. The cycle comes back
// modulo kCycleModulus.
Result<CommBall> DecodeBall(std::string_view msg);

// Cycles from a sent cycle (modulo kCycleModulus) to the receiver's
// `now_cycle`, assuming the message is less than kCycleModulus old.
std::int64_t CyclesSince(std::int64_t sent_cycle_mod, std::int64_t now_cycle);

}  // namespace ka::track
