#include "sim/vision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ka::sim {
namespace {

// a camera at the origin looking along +x, level
CameraPose LevelCamera() { return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }

Vec3 PointAt(double dist, double h_deg, double v_deg) {
  return FromSpherical({dist, h_deg * kDegToRad, v_deg * kDegToRad});
}

struct Moments {
  double mean = 0, sd = 0;
};
// mean and standard deviation; `q` removes the variance of rounding to q
// (Sheppard's correction, q^2 / 12)
Moments Stats(const std::vector<double>& e, double q) {
  double s = 0, ss = 0;
  for (double x : e) s += x;
  const double mean = s / static_cast<double>(e.size());
  for (double x : e) ss += (x - mean) * (x - mean);
  const double var = ss / static_cast<double>(e.size() - 1) - q * q / 12.0;
  return {mean, std::sqrt(var)};
}

TEST(Vision, DefaultsAreValid) {
  EXPECT_TRUE(Validate(VisionParams{}).ok());
  VisionParams p;
  p.interval_cycles = 0;
  EXPECT_NE(Validate(p).message().find("vision.interval_cycles"), std::string::npos);
  p = {};
  p.sigma_vertical_deg = -1;
  EXPECT_NE(Validate(p).message().find("vision.sigma_vertical_deg"), std::string::npos);
}

TEST(Vision, DescribeRegistersEveryFieldUnderVision) {
  VisionParams p;
  ParamRegistry r;
  Describe(p, r);
  EXPECT_EQ(r.entries().size(), 10u);
  for (const auto& e : r.entries()) EXPECT_EQ(e.key.rfind("vision.", 0), 0u) << e.key;
  ASSERT_TRUE(r.Set("vision.sigma_horizontal_deg", "0.3").ok());
  EXPECT_EQ(p.sigma_horizontal_deg, 0.3);
  ASSERT_TRUE(r.Set("vision.noise", "false").ok());
  EXPECT_FALSE(p.noise);
}

TEST(Vision, NoiseStatisticsMatchSimSparksModel) {
  const VisionParams p;
  Rng rng(11);
  const int n = 20000;
  const double dists[] = {4, 5, 6, 7, 8};
  const double dirs[][2] = {{10, -20}, {-35, -5}, {0, 0}, {45, 15}, {-50, -40}};
  std::vector<double> all_h, all_v;
  for (int k = 0; k < 5; ++k) {
    const double d = dists[k], h = dirs[k][0], v = dirs[k][1];
    std::vector<double> ed, eh, ev;
    for (int i = 0; i < n; ++i) {
      // true values spread over one rounding step, so that the rounding
      // error is independent of the noise and adds exactly q^2 / 12
      const double di = d + rng.Uniform(0, p.rounding), hi = h + rng.Uniform(0, p.rounding),
                   vi = v + rng.Uniform(0, p.rounding);
      const auto o = Observe(p, LevelCamera(), PointAt(di, hi, vi), {}, rng);
      ASSERT_TRUE(o.has_value());
      ed.push_back(o->distance_m - di);
      eh.push_back(o->horizontal_rad * kRadToDeg - hi);
      ev.push_back(o->vertical_rad * kRadToDeg - vi);
    }
    const Moments md = Stats(ed, p.rounding), mh = Stats(eh, p.rounding), mv = Stats(ev, p.rounding);
    const double sd_d = p.sigma_distance_pct * d / 100;
    std::printf("[vision] d=%.0f m: distance sd %.3f %% of d (model %.4f), horizontal sd %.4f deg (model %.4f), "
                "vertical sd %.4f deg (model %.4f)\n",
                d, 100 * md.sd / d, p.sigma_distance_pct, mh.sd, p.sigma_horizontal_deg, mv.sd, p.sigma_vertical_deg);
    EXPECT_NEAR(md.sd, sd_d, 0.05 * sd_d) << d;
    EXPECT_NEAR(mh.sd, p.sigma_horizontal_deg, 0.05 * p.sigma_horizontal_deg) << d;
    EXPECT_NEAR(mv.sd, p.sigma_vertical_deg, 0.05 * p.sigma_vertical_deg) << d;
    // unbiased without a calibration offset
    EXPECT_NEAR(md.mean, 0, 4 * sd_d / std::sqrt(n) + 1e-4);
    EXPECT_NEAR(mh.mean, 0, 0.01);
    EXPECT_NEAR(mv.mean, 0, 0.01);
    all_h.insert(all_h.end(), eh.begin(), eh.end());
    all_v.insert(all_v.end(), ev.begin(), ev.end());
  }
  // horizontal and vertical are not swapped: their ratio is the model's
  EXPECT_NEAR(Stats(all_h, p.rounding).sd / Stats(all_v, p.rounding).sd,
              p.sigma_horizontal_deg / p.sigma_vertical_deg, 0.03);
}

TEST(Vision, AngleErrorsAreGaussian) {
  VisionParams p;
  p.rounding = 0;  // the shape of the noise itself
  Rng rng(5);
  const int n = 40000;
  int h1 = 0, h2 = 0, v1 = 0, v2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto o = Observe(p, LevelCamera(), PointAt(6, 20, -10), {}, rng);
    const double eh = std::abs(o->horizontal_rad * kRadToDeg - 20) / p.sigma_horizontal_deg;
    const double ev = std::abs(o->vertical_rad * kRadToDeg + 10) / p.sigma_vertical_deg;
    h1 += eh <= 1, h2 += eh <= 2, v1 += ev <= 1, v2 += ev <= 2;
  }
  std::printf("[vision] within 1 sd: horizontal %.4f vertical %.4f; within 2 sd: %.4f %.4f (Gaussian 0.6827, 0.9545)\n",
              h1 / double(n), v1 / double(n), h2 / double(n), v2 / double(n));
  EXPECT_NEAR(h1 / double(n), 0.6827, 0.01);
  EXPECT_NEAR(h2 / double(n), 0.9545, 0.005);
  EXPECT_NEAR(v1 / double(n), 0.6827, 0.01);
  EXPECT_NEAR(v2 / double(n), 0.9545, 0.005);
}

TEST(Vision, ViewConeEdges) {
  const VisionParams p;
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    EXPECT_TRUE(Observe(p, LevelCamera(), PointAt(3, 59, 0), {}, rng).has_value());
    EXPECT_TRUE(Observe(p, LevelCamera(), PointAt(3, -59, 0), {}, rng).has_value());
    EXPECT_TRUE(Observe(p, LevelCamera(), PointAt(3, 0, 59), {}, rng).has_value());
    EXPECT_TRUE(Observe(p, LevelCamera(), PointAt(3, 0, -59), {}, rng).has_value());
    EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(3, 61, 0), {}, rng).has_value());
    EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(3, -61, 0), {}, rng).has_value());
    EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(3, 0, 61), {}, rng).has_value());
    EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(3, 0, -61), {}, rng).has_value());
    EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(3, 180, 0), {}, rng).has_value());
  }
  // the cone test comes before the noise: reported angles may exceed 60 deg
  int beyond = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto o = Observe(p, LevelCamera(), PointAt(3, 59.95, 0), {}, rng);
    ASSERT_TRUE(o.has_value());
    beyond += o->horizontal_rad * kRadToDeg > 60.0;
  }
  EXPECT_GT(beyond, 200);
  // a narrower cone from the parameters
  VisionParams narrow;
  narrow.cone_horizontal_deg = 90;
  EXPECT_FALSE(Observe(narrow, LevelCamera(), PointAt(3, 46, 0), {}, rng).has_value());
  EXPECT_TRUE(Observe(narrow, LevelCamera(), PointAt(3, 44, 0), {}, rng).has_value());
}

TEST(Vision, TooCloseIsNotReported) {
  const VisionParams p;
  Rng rng(1);
  EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(0.1, 0, 0), {}, rng).has_value());
  EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(0.05, 0, 0), {}, rng).has_value());
  EXPECT_TRUE(Observe(p, LevelCamera(), PointAt(0.12, 0, 0), {}, rng).has_value());
}

TEST(Vision, OutputIsRoundedAsTheServerPrintsIt) {
  const VisionParams p;
  Rng rng(9);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 pt = PointAt(rng.Uniform(0.5, 20), rng.Uniform(-55, 55), rng.Uniform(-55, 55));
    const auto o = Observe(p, LevelCamera(), pt, {}, rng);
    ASSERT_TRUE(o.has_value());
    // the same double as parsing the server's two-decimal text
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", o->distance_m);
    EXPECT_EQ(o->distance_m, std::stod(buf));
    const double h = o->horizontal_rad * kRadToDeg, v = o->vertical_rad * kRadToDeg;
    EXPECT_NEAR(h * 100, std::round(h * 100), 1e-6);
    EXPECT_NEAR(v * 100, std::round(v * 100), 1e-6);
    std::snprintf(buf, sizeof buf, "%.2f", h);
    EXPECT_EQ(o->horizontal_rad, std::stod(buf) * kDegToRad);
  }
  // without noise the rounding alone is left: 3.14159 m -> 3.14 m
  VisionParams quiet;
  quiet.noise = false;
  const auto o = Observe(quiet, LevelCamera(), PointAt(3.14159, 12.3456, 0), {}, rng);
  EXPECT_EQ(o->distance_m, 3.14);
  EXPECT_EQ(o->horizontal_rad, 12.35 * kDegToRad);
  EXPECT_EQ(o->vertical_rad, 0.0);
}

TEST(Vision, CalibrationOffsetBoundsAndConstancy) {
  const VisionParams p;
  Rng rng(21);
  double lo = 1, hi = -1, sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 c = DrawCalibrationOffset(p, rng);
    for (double x : {c.x, c.y, c.z}) {
      EXPECT_LE(std::abs(x), p.calibration_max_m);
      lo = std::min(lo, x), hi = std::max(hi, x), sum += x;
    }
  }
  EXPECT_LT(lo, -0.0049);
  EXPECT_GT(hi, 0.0049);
  EXPECT_NEAR(sum / 30000, 0, 1e-4);
  // one agent's offset is fixed by its stream; agents differ
  const Rng root(77);
  Rng a1 = root.Split(1), a1_again = root.Split(1), a2 = root.Split(2);
  const Vec3 c1 = DrawCalibrationOffset(p, a1);
  EXPECT_EQ(c1, DrawCalibrationOffset(p, a1_again));
  EXPECT_NE(c1, DrawCalibrationOffset(p, a2));
  // noise off: zero, but the stream moves on by the same three draws
  VisionParams quiet;
  quiet.noise = false;
  Rng x(5), y(5);
  EXPECT_EQ(DrawCalibrationOffset(quiet, x), Vec3{});
  DrawCalibrationOffset(p, y);
  EXPECT_EQ(x.NextU64(), y.NextU64());
}

TEST(Vision, CalibrationOffsetMovesOnlyTheAngles) {
  VisionParams p;
  p.sigma_distance_pct = p.sigma_horizontal_deg = p.sigma_vertical_deg = 0;  // the offset alone
  p.rounding = 0;
  Rng rng(2);
  const Vec3 offset{0.004, -0.005, 0.003};
  const Vec3 pt{2, 0.5, -0.4};
  const auto o = Observe(p, LevelCamera(), pt, offset, rng);
  ASSERT_TRUE(o.has_value());
  // the distance is the true one (simspark-measured.md) ...
  EXPECT_DOUBLE_EQ(o->distance_m, Norm(pt));
  // ... the angles are those of the shifted point (to the arctangent's 1.2e-5 rad)
  const Spherical s = ToSpherical(pt + offset);
  EXPECT_NEAR(o->horizontal_rad, s.horizontal, 1.2e-5);
  EXPECT_NEAR(o->vertical_rad, s.vertical, 1.2e-5);
  EXPECT_GT(std::abs(o->horizontal_rad - ToSpherical(pt).horizontal), 1e-3);
  // the offset is in the field frame: a turned camera sees it turned
  const CameraPose turned = ToField(LevelCamera(), {{0, 0}, kPi / 2});
  const auto t = Observe(p, turned, {-0.5, 2, -0.4}, {0.005, 0, 0}, rng);
  EXPECT_NEAR(t->horizontal_rad, ToSpherical(Vec3{2, 0.5 - 0.005, -0.4}).horizontal, 1.2e-5);
  // with the default noise a fixed offset is a constant bias of the angle mean
  const VisionParams noisy;
  double sum_h = 0;
  for (int i = 0; i < 20000; ++i) sum_h += Observe(noisy, LevelCamera(), {1, 0, 0}, {0, 0.005, 0}, rng)->horizontal_rad;
  EXPECT_NEAR(sum_h / 20000, std::atan2(0.005, 1), 0.005 * kDegToRad);
}

TEST(Vision, SameSeedSameBits) {
  const VisionParams p;
  auto run = [&](std::uint64_t seed) {
    Rng rng(seed);
    const Vec3 cal = DrawCalibrationOffset(p, rng);
    std::vector<double> out;
    for (int i = 0; i < 500; ++i) {
      const auto o = Observe(p, LevelCamera(), PointAt(1 + i % 9, (i % 100) - 50, (i % 60) - 30), cal, rng);
      if (o) out.insert(out.end(), {o->distance_m, o->horizontal_rad, o->vertical_rad});
    }
    return out;
  };
  EXPECT_EQ(run(123), run(123));
  EXPECT_NE(run(123), run(124));
}

TEST(Vision, UnseenPointsDrawNothing) {
  const VisionParams p;
  Rng a(8), b(8);
  EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(3, 90, 0), {}, a).has_value());
  EXPECT_FALSE(Observe(p, LevelCamera(), PointAt(0.05, 0, 0), {}, a).has_value());
  EXPECT_EQ(a.NextU64(), b.NextU64());
}

TEST(Vision, WorksInTheFieldFrameOfARobotWithItsNeck) {
  const VisionParams p;
  Rng rng(4);
  const CameraPose walk = ComputeCameraPose({}, {}, 30 * kDegToRad, 0);
  const CameraPose cam = ToField(walk, {{2, 1}, kPi / 2});  // robot faces +y
  // a point 4 m straight ahead of the robot at head height: 30 deg to the right
  const auto o = Observe(p, cam, {2, 5, cam.origin.z}, {}, rng);
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR(o->horizontal_rad * kRadToDeg, -30, 0.6);
  EXPECT_NEAR(o->vertical_rad * kRadToDeg, 0, 0.6);
  EXPECT_NEAR(o->distance_m, Norm(Vec3{2, 5, cam.origin.z} - cam.origin), 0.03);
  // behind the robot: not seen
  EXPECT_FALSE(Observe(p, cam, {2, -3, 0.04}, {}, rng).has_value());
}

}  // namespace
}  // namespace ka::sim
