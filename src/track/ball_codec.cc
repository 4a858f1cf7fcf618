#include "track/ball_codec.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ka::track {
namespace {

constexpr int kBase = 89;
constexpr int kFieldDigits = 3;
constexpr std::int64_t kFieldMax = kCycleModulus - 1;  // 89^3 - 1
constexpr std::int64_t kPosLevels = 320001;             // 32 m / 0.1 mm + 1
constexpr std::int64_t kVelLevels = 200001;             // 20 m/s / 0.1 mm/s + 1
static_assert(kPosLevels - 1 <= kFieldMax && kVelLevels - 1 <= kFieldMax);

// the 89 characters the server passes intact, in ascending order, and the reverse map
struct Alphabet {
  std::array<char, kBase> sym{};
  std::array<int, 256> val{};
  constexpr Alphabet() {
    for (int& v : val) v = -1;
    int n = 0;
    for (int c = 0x21; c <= 0x7E; ++c) {
      // not '(' or ')', which the say effector refuses, nor a quote or a backslash, which the
      // server's S-expression parser cuts the message at (simspark::ValidateSay)
      if (c == '(' || c == ')' || c == '"' || c == '\'' || c == '\\') continue;
      sym[n] = static_cast<char>(c);
      val[c] = n++;
    }
  }
};
constexpr Alphabet kAlphabet;

int DigitOf(char c) { return kAlphabet.val[static_cast<unsigned char>(c)]; }

// a value in [-range, range] to an integer level in [0, 2 range / step]
// (0 maps to the middle level exactly)
std::int64_t Half(double range, double step) { return std::llround(range / step); }
std::int64_t Quantise(double v, double range, double step) {
  const double c = std::clamp(v, -range, range);
  return std::clamp<std::int64_t>(std::llround(c / step), -Half(range, step), Half(range, step)) + Half(range, step);
}
double Dequantise(std::int64_t q, double range, double step) {
  return static_cast<double>(q - Half(range, step)) * step;
}

void PutField(std::string& out, std::int64_t v) {
  char d[kFieldDigits];
  for (int i = kFieldDigits - 1; i >= 0; --i) {
    d[i] = kAlphabet.sym[static_cast<std::size_t>(v % kBase)];
    v /= kBase;
  }
  out.append(d, kFieldDigits);
}

// weighted digit sum: a swap of two characters changes it too
int Checksum(std::string_view body) {
  int sum = 0;
  for (std::size_t i = 0; i < body.size(); ++i) sum = (sum + DigitOf(body[i]) * static_cast<int>(i + 1)) % kBase;
  return sum;
}

}  // namespace

bool IsSayChar(char c) { return DigitOf(c) >= 0; }

Result<std::string> EncodeBall(const CommBall& b) {
  // refuse what cannot be quantised
  if (!std::isfinite(b.pos_m.x) || !std::isfinite(b.pos_m.y) || !std::isfinite(b.vel_mps.x) ||
      !std::isfinite(b.vel_mps.y))
    return Status::Error("ball codec: non-finite ball state");

  // tag, then the five fields (zeros for an invalid ball)
  std::string out;
  out.reserve(kCommBallChars);
  out.push_back(b.valid ? 'B' : 'N');
  const CommBall z = b.valid ? b : CommBall{false, {}, {}, 0};
  PutField(out, Quantise(z.pos_m.x, kCommPosRangeM, kCommPosStepM));
  PutField(out, Quantise(z.pos_m.y, kCommPosRangeM, kCommPosStepM));
  PutField(out, Quantise(z.vel_mps.x, kCommVelRangeMps, kCommVelStepMps));
  PutField(out, Quantise(z.vel_mps.y, kCommVelRangeMps, kCommVelStepMps));
  const std::int64_t cyc = ((b.cycle % kCycleModulus) + kCycleModulus) % kCycleModulus;
  PutField(out, cyc);

  // the check character over everything before it
  out.push_back(kAlphabet.sym[static_cast<std::size_t>(Checksum(out))]);
  return out;
}

Result<CommBall> DecodeBall(std::string_view msg) {
  // shape: length, tag, legal characters, checksum
  if (msg.size() != kCommBallChars)
    return Status::Error("ball codec: expected " + std::to_string(kCommBallChars) + " characters, got " +
                         std::to_string(msg.size()));
  if (msg[0] != 'B' && msg[0] != 'N') return Status::Error("ball codec: unknown tag");
  for (char c : msg)
    if (!IsSayChar(c)) return Status::Error("ball codec: illegal character");
  const std::string_view body = msg.substr(0, kCommBallChars - 1);
  if (DigitOf(msg.back()) != Checksum(body)) return Status::Error("ball codec: checksum mismatch");

  // the five fields
  std::int64_t f[5];
  for (int i = 0; i < 5; ++i) {
    std::int64_t v = 0;
    for (int d = 0; d < kFieldDigits; ++d) v = v * kBase + DigitOf(msg[1 + i * kFieldDigits + d]);
    f[i] = v;
  }
  if (f[0] >= kPosLevels || f[1] >= kPosLevels || f[2] >= kVelLevels || f[3] >= kVelLevels)
    return Status::Error("ball codec: field out of range");

  // an invalid ball carries the zero levels; anything else is malformed
  const bool valid = msg[0] == 'B';
  const std::int64_t pos0 = Half(kCommPosRangeM, kCommPosStepM), vel0 = Half(kCommVelRangeMps, kCommVelStepMps);
  if (!valid && (f[0] != pos0 || f[1] != pos0 || f[2] != vel0 || f[3] != vel0))
    return Status::Error("ball codec: a 'no ball' message with a ball state");

  CommBall b;
  b.valid = valid;
  b.pos_m = {Dequantise(f[0], kCommPosRangeM, kCommPosStepM), Dequantise(f[1], kCommPosRangeM, kCommPosStepM)};
  b.vel_mps = {Dequantise(f[2], kCommVelRangeMps, kCommVelStepMps),
               Dequantise(f[3], kCommVelRangeMps, kCommVelStepMps)};
  b.cycle = f[4];
  return b;
}

std::int64_t CyclesSince(std::int64_t sent_cycle_mod, std::int64_t now_cycle) {
  const std::int64_t now_mod = ((now_cycle % kCycleModulus) + kCycleModulus) % kCycleModulus;
  return ((now_mod - sent_cycle_mod) % kCycleModulus + kCycleModulus) % kCycleModulus;
}

}  // namespace ka::track
