// Monte Carlo localisation on a simulated run in a hand-made room: with odometry that drifts
// (a heading bias like a 1 % wheel-diameter error, and a turn scale error) the filter's pose
// stays close to the truth while odometry wanders off; seeded runs repeat exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mapping_test_support.hpp"
#include "robot/mapping/motion_model.hpp"
#include "robot/mapping/particle_filter.hpp"
#include "robot/rng/rng.hpp"

namespace ab {
namespace {

struct RunErrors {
  double odometry_final_m = 0.0;
  double mcl_final_m = 0.0;
  double odometry_rms_m = 0.0;
  double mcl_rms_m = 0.0;
  Pose2 mcl_end;
};

// Two laps of a rectangle in the room, turning on the spot at the corners.
RunErrors simulate(std::uint64_t seed) {
  const StorePlan world = test::roomWorld();
  const BinaryGrid truth = rasterizeWorld(world, floorGeometry(world, 0.05));
  LocalizationParams params;
  params.particles = 300;
  const std::vector<std::array<double, 2>> corners{{1.5, 3.5}, {8.5, 3.5}, {8.5, 1.0}, {1.0, 1.0}};
  Pose2 pose{1.5, 3.5, 0.0}, odom{};  // odometry frame = start pose
  const Pose2 start = pose;
  MonteCarloLocalizer mcl(params, start, seed);
  mcl.setMap(truth);
  Rng noise(99);
  RunErrors e;
  int samples = 0, since_scan = 0;
  auto move = [&](double d, double dth) {
    pose = pose.compose({d, 0.0, dth});
    odom = odom.compose({d, 0.0, 1.03 * dth + 0.025 * d});  // the drift
    LidarScan scan;
    const LidarScan* s = nullptr;
    if (++since_scan == 5) {
      since_scan = 0;
      scan = test::marchScan(truth, pose);
      for (double& r : scan.ranges_m) r += std::isfinite(r) ? noise.normal(0.0, 0.01) : 0.0;
      s = &scan;
    }
    mcl.update(odom, s);
    const Pose2 o = start.compose(odom), m = mcl.estimate();
    const double eo = std::hypot(o.x_m - pose.x_m, o.y_m - pose.y_m);
    const double em = std::hypot(m.x_m - pose.x_m, m.y_m - pose.y_m);
    e.odometry_rms_m += eo * eo;
    e.mcl_rms_m += em * em;
    e.odometry_final_m = eo;
    e.mcl_final_m = em;
    ++samples;
  };
  for (int lap = 0; lap < 2; ++lap) {
    for (std::size_t k = 1; k <= corners.size(); ++k) {
      const auto& to = corners[k % corners.size()];
      const double heading = std::atan2(to[1] - pose.y_m, to[0] - pose.x_m);
      const double turn = wrapAngle(heading - pose.yaw_rad);
      const int turn_steps = static_cast<int>(std::ceil(std::abs(turn) / 0.05));
      for (int i = 0; i < turn_steps; ++i) move(0.0, turn / turn_steps);
      const double dist = std::hypot(to[0] - pose.x_m, to[1] - pose.y_m);
      const int steps = static_cast<int>(std::ceil(dist / 0.02));
      for (int i = 0; i < steps; ++i) move(dist / steps, 0.0);
    }
  }
  e.odometry_rms_m = std::sqrt(e.odometry_rms_m / samples);
  e.mcl_rms_m = std::sqrt(e.mcl_rms_m / samples);
  e.mcl_end = mcl.estimate();
  return e;
}

TEST(MappingMcl, CorrectsDriftingOdometry) {
  const RunErrors e = simulate(5);
  EXPECT_GT(e.odometry_final_m, 0.5);
  EXPECT_LT(e.mcl_final_m, 0.10);
  EXPECT_LT(e.mcl_rms_m, 0.10);
  EXPECT_LT(e.mcl_rms_m, e.odometry_rms_m / 5.0);
}

TEST(MappingMcl, SameSeedSameBelief) {
  const RunErrors a = simulate(5), b = simulate(5);
  EXPECT_EQ(a.mcl_end.x_m, b.mcl_end.x_m);
  EXPECT_EQ(a.mcl_end.y_m, b.mcl_end.y_m);
  EXPECT_EQ(a.mcl_end.yaw_rad, b.mcl_end.yaw_rad);
}

TEST(MappingMcl, LikelihoodFieldMeasuresToObstacleSurfaces) {
  // A solid 1 m block [2, 3]^2 on a 0.1 m grid: its centre cell is 0.4 m (4 cells) from the
  // nearest surface cell, a free cell 0.3 m left of the block 0.3 m from it.
  StorePlan w;
  w.floor_size_m = {6.0, 6.0};
  w.floor_center_m = {3.0, 3.0};
  w.walls = {test::box(2.5, 2.5, 1.0, 1.0)};
  const LikelihoodField f(rasterizeWorld(w, floorGeometry(w, 0.1)), 2.0);
  EXPECT_NEAR(f.distance_m(2.55, 2.55), 0.4, 1e-6);
  EXPECT_NEAR(f.distance_m(1.75, 2.55), 0.3, 1e-6);
  EXPECT_NEAR(f.distance_m(2.05, 2.55), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(f.distance_m(-1.0, 2.55), 2.0);  // off the grid
}

TEST(MappingMcl, MotionModelWithoutNoiseFollowsOdometryExactly) {
  LocalizationParams p;
  p.alpha1 = p.alpha2 = p.alpha3 = p.alpha4 = 0.0;
  const Pose2 before{1.0, 2.0, 0.3}, after{1.5, 2.4, -0.2};
  const OdometryStep step = decomposeOdometry(before, after);
  EXPECT_NEAR(step.trans_m, std::hypot(0.5, 0.4), 1e-12);
  EXPECT_NEAR(step.rot1_rad, std::atan2(0.4, 0.5) - 0.3, 1e-12);
  Rng rng(1);
  // Applied to a particle elsewhere, the same relative motion lands it at particle ∘ (before⁻¹ ∘
  // after).
  const Pose2 particle{-3.0, 0.5, 2.0};
  const Pose2 moved = sampleMotion(particle, step, p, rng);
  const Pose2 expected = particle.compose(before.between(after));
  EXPECT_NEAR(moved.x_m, expected.x_m, 1e-12);
  EXPECT_NEAR(moved.y_m, expected.y_m, 1e-12);
  EXPECT_NEAR(moved.yaw_rad, expected.yaw_rad, 1e-12);
}

TEST(MappingMcl, MotionNoiseGrowsWithTranslation) {
  LocalizationParams p;
  p.alpha1 = p.alpha2 = p.alpha4 = 0.0;
  p.alpha3 = 0.04;  // translation std = 0.2 * trans
  Rng rng(3);
  const OdometryStep step = decomposeOdometry({0, 0, 0}, {1.0, 0.0, 0.0});
  double sum = 0.0, sum_sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = sampleMotion({0, 0, 0}, step, p, rng).x_m;
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 0.2, 0.005);
}

}  // namespace
}  // namespace ab
