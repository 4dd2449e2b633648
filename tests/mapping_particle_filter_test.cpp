// Monte Carlo localisation against answers known without the filter: an exact (analytic) lidar in
// a room of boxes; the plan-geometry map has none of the raster's face offsets; the recovery
// finds a heading the odometry lost; beams into a built map's unseen cells are not scored;
// drifting odometry is corrected on the plan map; the built map's start is exact; seeded runs
// repeat; the filter runs only when it should.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mapping_test_support.hpp"
#include "robot/mapping/particle_filter.hpp"

namespace ab {
namespace {

// Range from `o` along direction `a` to the nearest box of the world (slab test in each box's
// frame), +inf beyond range_max.
double castExact(const StorePlan& w, double ox, double oy, double a, double range_max) {
  double best = std::numeric_limits<double>::infinity();
  auto hit = [&](const Vec2& c, const Vec2& size, double yaw) {
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    const double px = cy * (ox - c[0]) + sy * (oy - c[1]),
                 py = -sy * (ox - c[0]) + cy * (oy - c[1]);
    const double dx = cy * std::cos(a) + sy * std::sin(a),
                 dy = -sy * std::cos(a) + cy * std::sin(a);
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    const double p[2] = {px, py}, d[2] = {dx, dy}, h[2] = {0.5 * size[0], 0.5 * size[1]};
    for (int k = 0; k < 2; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        if (std::abs(p[k]) > h[k]) return;
        continue;
      }
      double ta = (-h[k] - p[k]) / d[k], tb = (h[k] - p[k]) / d[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 <= t1) best = std::min(best, t0);
  };
  for (const BoxObstacle& b : w.walls) hit(b.center_m, b.size_m, b.yaw_rad);
  for (const BoxObstacle& b : w.tables) hit(b.center_m, b.size_m, b.yaw_rad);
  return best <= range_max ? best : std::numeric_limits<double>::infinity();
}

// 241 beams over 240 degrees from a mount 0.2 m ahead of the base, ranges 0.02 .. range_max_m.
LidarScan exactScan(const StorePlan& w, const Pose2& base, double range_max_m = 5.6) {
  const int rays = 241;
  const double fov = 4.0 * std::numbers::pi / 3.0;
  LidarScan s{0.0, -0.5 * fov, fov / (rays - 1), 0.02, range_max_m, 0.2, 0.0, {}};
  const Pose2 sensor = base.compose({s.mount_x_m, 0.0, 0.0});
  for (int i = 0; i < rays; ++i)
    s.ranges_m.push_back(castExact(w, sensor.x_m, sensor.y_m,
                                   sensor.yaw_rad + s.angle_min_rad + i * s.angle_increment_rad,
                                   range_max_m));
  return s;
}

// A 12 x 6 m hall whose west wall's face is at x = 0.21 (inside a 5 cm cell: the raster moves it
// to 0.25) and whose other faces lie on cell edges; the east end is beyond the lidar's range
// from the west half, so only the west wall fixes x there.
StorePlan hall() {
  StorePlan w;
  w.floor_size_m = {12.0, 6.0};
  w.floor_center_m = {6.0, 3.0};
  w.walls = {test::box(0.105, 3.0, 0.21, 6.0), test::box(11.9, 3.0, 0.2, 6.0),
             test::box(6.0, 0.1, 12.0, 0.2), test::box(6.0, 5.9, 12.0, 0.2),
             test::box(3.0, 2.0, 0.5, 0.5)};
  return w;
}

// The robot stands at `truth` (and is told so) and rocks on the spot +-0.15 rad, perfect odometry
// and exact sweeps: the belief's position error after `steps` sweeps.
double standingError(MonteCarloLocalizer& mcl, const StorePlan& w, const Pose2& truth, int steps) {
  for (int k = 0; k <= steps; ++k) {
    const double dyaw = (k % 4 == 1 || k % 4 == 2) ? 0.15 : 0.0;
    const Pose2 pose{truth.x_m, truth.y_m, truth.yaw_rad + dyaw};
    const LidarScan scan = exactScan(w, pose);
    mcl.update({0.0, 0.0, dyaw}, &scan);
  }
  const Pose2 e = mcl.estimate();
  return std::hypot(e.x_m - truth.x_m, e.y_m - truth.y_m);
}

TEST(MappingParticleFilter, PlanMapHasNoRasterBias) {
  const StorePlan w = hall();
  const GridGeometry g = floorGeometry(w, 0.05);
  const Pose2 truth{1.6, 2.9, std::numbers::pi};  // facing the west wall, 1.39 m from it
  LocalizationParams p;
  MonteCarloLocalizer exact(p, truth, 7), raster(p, truth, 7);
  exact.setMap(w, g);
  raster.setMap(rasterizeWorld(w, g));
  EXPECT_LT(standingError(exact, w, truth, 40), 0.005);
  // The raster's west face is 4 cm into the hall: the belief follows it by about as much.
  EXPECT_GT(standingError(raster, w, truth, 40), 0.02);
}

// A collision turns the base by 0.4 rad that the odometry does not see (here the other way
// round: the odometry turns, the base does not), far beyond the motion noise. The robot rocks on
// the spot; returns the belief's heading error after `steps` sweeps (the slip comes at sweep 4).
double headingErrorAfterSlip(const LocalizationParams& p, int steps) {
  const StorePlan w = hall();
  const Pose2 truth{2.5, 3.0, 0.3};
  MonteCarloLocalizer mcl(p, truth, 11);
  mcl.setMap(w, floorGeometry(w, 0.05));
  const double slip = 0.4;
  for (int k = 0; k <= steps; ++k) {
    const double dyaw = (k % 4 == 1 || k % 4 == 2) ? 0.15 : 0.0;
    const Pose2 pose{truth.x_m, truth.y_m, truth.yaw_rad + dyaw};
    const LidarScan scan = exactScan(w, pose);
    mcl.update({0.0, 0.0, dyaw + (k >= 4 ? slip : 0.0)}, &scan);
  }
  const Pose2 e = mcl.estimate();
  const double true_yaw = truth.yaw_rad + ((steps % 4 == 1 || steps % 4 == 2) ? 0.15 : 0.0);
  return std::abs(wrapAngle(e.yaw_rad - true_yaw));
}

TEST(MappingParticleFilter, RecoversFromATurnTheOdometryMissed) {
  // Eight sweeps after the slip, four filter runs: the recovery has found the heading again,
  // while without it the cloud still crawls towards it by the motion noise of each run.
  LocalizationParams p;
  EXPECT_LT(headingErrorAfterSlip(p, 12), 0.01);
  p.recovery_alpha_slow = p.recovery_alpha_fast = 0.0;  // amcl's default: no recovery
  EXPECT_GT(headingErrorAfterSlip(p, 12), 0.1);
}

TEST(MappingParticleFilter, UnseenCellsOfABuiltMapAreNotScored) {
  const StorePlan w = hall();
  const GridGeometry g = floorGeometry(w, 0.05);
  const BinaryGrid truth = rasterizeWorld(w, g);
  // The built map has seen x < 4 only.
  CellMap seen{g, std::vector<Cell>(g.cells())};
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) {
      const std::size_t i = g.index(ix, iy);
      seen.cells[i] = g.centerX(ix) > 4.0 ? Cell::Unknown
                      : truth.occupied[i] ? Cell::Occupied
                                          : Cell::Free;
    }
  LocalizationParams p;
  p.map = LocalizationMap::Built;
  p.beams = 100000;                 // every usable beam
  const Pose2 pose{3.6, 3.0, 0.0};  // facing east, into the unseen part
  const LidarScan scan = exactScan(w, pose);
  // The same sweep with the beams that end beyond x = 4 made invalid: the same score.
  LidarScan cut = scan;
  const Pose2 sensor = pose.compose({scan.mount_x_m, 0.0, 0.0});
  int unseen = 0;
  for (std::size_t i = 0; i < cut.ranges_m.size(); ++i) {
    const double a = sensor.yaw_rad + cut.angle_min_rad + i * cut.angle_increment_rad;
    if (std::isfinite(cut.ranges_m[i]) && sensor.x_m + cut.ranges_m[i] * std::cos(a) > 4.0) {
      cut.ranges_m[i] = std::numeric_limits<double>::infinity();
      ++unseen;
    }
  }
  ASSERT_GT(unseen, 20);
  MonteCarloLocalizer mcl(p, pose, 1);
  mcl.setMap(seen);
  const double with_gate = mcl.logLikelihood(scan, pose);
  EXPECT_DOUBLE_EQ(with_gate, mcl.logLikelihood(cut, pose));
  // Scored as free space they would cost: the unseen part reads far from every obstacle.
  mcl.setMap(unknownAsFree(seen));
  EXPECT_LT(mcl.logLikelihood(scan, pose), with_gate - 10.0);
}

// Squared position errors summed over the steps of a run, and where the belief ended.
struct LapErrors {
  double odometry_sq_m2 = 0.0, mcl_sq_m2 = 0.0, mcl_final_m = 0.0;
  std::size_t steps = 0;
  Pose2 end;
  double odometryRms() const { return std::sqrt(odometry_sq_m2 / static_cast<double>(steps)); }
  double mclRms() const { return std::sqrt(mcl_sq_m2 / static_cast<double>(steps)); }
};

// Two laps of an oval in the test room, driving and turning at once: 6.5 m straights joined by
// half circles of 1.3 m radius, turning right, in 2 cm steps (forward distance, turn).
std::vector<std::array<double, 2>> ovalSteps() {
  constexpr double kStep_m = 0.02, kRadius_m = 1.3, kStraight_m = 6.5;
  const int straight = static_cast<int>(std::lround(kStraight_m / kStep_m));
  const int arc = static_cast<int>(std::lround(std::numbers::pi * kRadius_m / kStep_m));
  std::vector<std::array<double, 2>> steps;
  for (int half = 0; half < 4; ++half) {
    steps.insert(steps.end(), straight, {kStep_m, 0.0});
    steps.insert(steps.end(), arc, {kStep_m, -std::numbers::pi / arc});
  }
  return steps;
}

// The oval from (1.8, 3.5) facing +x, with odometry whose heading drifts (3 % turn scale error
// and 0.025 rad per m, like a 1 % wheel diameter error), exact sweeps every fifth step.
LapErrors lapRoom(std::uint64_t seed) {
  const StorePlan w = test::roomWorld();
  LocalizationParams p;
  p.particles = 300;
  const Pose2 start{1.8, 3.5, 0.0};
  Pose2 pose = start, odom{};
  MonteCarloLocalizer mcl(p, start, seed);
  mcl.setMap(w, floorGeometry(w, 0.05));
  LapErrors r;
  const std::vector<std::array<double, 2>> steps = ovalSteps();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto [d, dth] = steps[k];
    pose = pose.compose({d, 0.0, dth});
    odom = odom.compose({d, 0.0, 1.03 * dth + 0.025 * d});
    if (k % 5 == 4) {
      const LidarScan scan = exactScan(w, pose);
      mcl.update(odom, &scan);
    } else {
      mcl.update(odom, nullptr);
    }
    const Pose2 o = start.compose(odom), m = mcl.estimate();
    r.odometry_sq_m2 += std::pow(o.x_m - pose.x_m, 2) + std::pow(o.y_m - pose.y_m, 2);
    r.mcl_final_m = std::hypot(m.x_m - pose.x_m, m.y_m - pose.y_m);
    r.mcl_sq_m2 += r.mcl_final_m * r.mcl_final_m;
  }
  r.steps = steps.size();
  r.end = mcl.estimate();
  return r;
}

TEST(MappingParticleFilter, CorrectsDriftingOdometryOnThePlanMap) {
  const LapErrors r = lapRoom(5);
  EXPECT_GT(r.odometryRms(), 0.5);
  EXPECT_LT(r.mclRms(), 0.02);
  EXPECT_LT(r.mcl_final_m, 0.02);
}

TEST(MappingParticleFilter, SeededRunsRepeat) {
  const LapErrors a = lapRoom(5), b = lapRoom(5), c = lapRoom(6);
  EXPECT_EQ(a.end.x_m, b.end.x_m);
  EXPECT_EQ(a.end.y_m, b.end.y_m);
  EXPECT_EQ(a.end.yaw_rad, b.end.yaw_rad);
  EXPECT_NE(a.end.x_m, c.end.x_m);
}

TEST(MappingParticleFilter, BuiltMapStartsAtTheBelievedStart) {
  LocalizationParams p;
  p.map = LocalizationMap::Built;
  const Pose2 start{1.0, 2.0, 0.5};
  MonteCarloLocalizer built(p, start, 3);
  EXPECT_LT(built.covariance().norm(), 1e-20);
  p.map = LocalizationMap::Known;
  MonteCarloLocalizer known(p, start, 3);
  EXPECT_NEAR(std::sqrt(known.covariance()(0, 0)), p.init_std_xy_m, 0.01);
}

TEST(MappingParticleFilter, RunsOnlyWithMapSweepAndEnoughMotion) {
  const StorePlan w = hall();
  LocalizationParams p;
  const Pose2 start{2.0, 3.0, 0.0};
  MonteCarloLocalizer mcl(p, start, 1);
  const LidarScan scan = exactScan(w, start);
  EXPECT_FALSE(mcl.update({0.0, 0.0, 0.0}, &scan));  // the first odometry only sets the origin
  EXPECT_FALSE(mcl.update({0.5, 0.0, 0.0}, &scan));  // no map yet
  mcl.setMap(w, floorGeometry(w, 0.05));
  EXPECT_FALSE(mcl.update({0.55, 0.0, 0.0}, nullptr));                    // no sweep
  EXPECT_TRUE(mcl.update({0.55, 0.0, 0.0}, &scan));                       // 0.55 m since origin
  EXPECT_FALSE(mcl.update({0.6, 0.0, 0.05}, &scan));                      // 5 cm, 0.05 rad
  EXPECT_TRUE(mcl.update({0.6, 0.0, p.update_min_a_rad + 0.01}, &scan));  // turned enough
  EXPECT_EQ(mcl.runs(), 2);
}

}  // namespace
}  // namespace ab
