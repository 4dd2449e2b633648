// End-to-end episode tests on the real simulator: odometry with all noise off drifts < 1 mm per
// 100 m; UMBmark recovers injected kinematic errors; sixfold wheel lag bends the seed
// controller's path, the pursuit controller tracks, and what the reference project's matching fix
// changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

double metric(const EpisodeOutput& out, std::string_view name) {
  return out.row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
}

EpisodeOutput runWith(const std::string& file, const std::vector<Override>& sets) {
  LoadOptions options;
  options.overrides = sets;
  const ScenarioSet set = loadScenario(file, options);
  EpisodeOutput out = runEpisode(set.configs.front(), 0, 0, false);
  EXPECT_EQ(out.row.status, EpisodeStatus::Ok) << out.row.message;
  return out;
}

const std::string kUmbmark = std::string(AB_SOURCE_DIR) + "/scenarios/umbmark.yaml";
// The reference project's route through the store (ci.yaml, one configuration, camera and map off).
const std::string kRoute = std::string(AB_SOURCE_DIR) + "/scenarios/ci.yaml";
const std::vector<Override> kRouteOnly = {
    {"matrix", "{}"}, {"robot.sensors.camera.enabled", "false"}, {"mapping.enabled", "false"}};

std::vector<Override> route(std::vector<Override> more) {
  std::vector<Override> sets = kRouteOnly;
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

TEST(EpisodeDrift, NoiseOffSquaresDriftUnderOneMillimetrePer100m) {
  // Ten 4 m squares with 40 turns on the spot: over 150 m driven.
  const EpisodeOutput out = runWith(kUmbmark, {{"robot.noise.enabled", "false"},
                                               {"robot.base.wheel_diameter_ratio", "1"},
                                               {"robot.base.track_scale", "1"}});
  ASSERT_GT(metric(out, "distance_m"), 150.0);
  EXPECT_LT(metric(out, "drift_per_100m_m"), 0.001);
  EXPECT_NEAR(metric(out, "umbmark_ed"), 1.0, 2e-5);
  EXPECT_NEAR(metric(out, "umbmark_eb"), 1.0, 1e-4);
}

TEST(EpisodeDrift, NoiseOffStoreRouteDriftsUnderOneMillimetrePer100m) {
  // The reference project's route (about 20 m, with the store's unequal wheel lag bending the
  // path): wheel lag alone, with exact encoders, must not make odometry drift.
  const EpisodeOutput out = runWith(kRoute, route({{"robot.noise.enabled", "false"}}));
  ASSERT_GT(metric(out, "distance_m"), 15.0);
  EXPECT_EQ(metric(out, "waypoints_reached"), 9.0);
  EXPECT_LT(metric(out, "drift_per_100m_m"), 0.001)
      << "drift " << metric(out, "drift_final_m") << " m over " << metric(out, "distance_m");
  EXPECT_EQ(metric(out, "collisions"), 0.0);
}

TEST(EpisodeDrift, NoiseOnDriftsMoreThanNoiseOff) {
  const double off =
      metric(runWith(kRoute, route({{"robot.noise.enabled", "false"}})), "drift_final_m");
  const double on = metric(runWith(kRoute, route({})), "drift_final_m");
  EXPECT_GT(on, 2.0 * off) << "on " << on << " off " << off;
}

TEST(EpisodeUmbmark, RecoversInjectedWheelDiameterRatioAndTrackScale) {
  const EpisodeOutput out = runWith(kUmbmark, {{"robot.noise.enabled", "false"},
                                               {"robot.base.wheel_diameter_ratio", "1.002"},
                                               {"robot.base.track_scale", "1.01"}});
  EXPECT_GE(metric(out, "umbmark_ed"), 1.0018);
  EXPECT_LE(metric(out, "umbmark_ed"), 1.0022);
  EXPECT_GE(metric(out, "umbmark_eb"), 1.009);
  EXPECT_LE(metric(out, "umbmark_eb"), 1.011);
  EXPECT_GT(metric(out, "umbmark_emax_syst_m"), 0.1);
}

// scenarios/wheel-lag.yaml: 8 m straight down an aisle. Configs: controller × matching × motors.
struct LagRun {
  double cross_track_m, time_s;
};

// `weak_left`: the store's left motor (six times the right's lag, a sixth of its acceleration
// speeding up); else both motors equal.
LagRun lagRun(const std::string& controller, bool matching, bool weak_left) {
  const EpisodeOutput out =
      runWith(std::string(AB_SOURCE_DIR) + "/scenarios/wheel-lag.yaml",
              {{"robot.noise.enabled", "false"},
               {"matrix", "{}"},
               {"control.controller", controller},
               {"control.velocity_matching", matching ? "true" : "false"},
               {"robot.wheels.tau_left_s", weak_left ? "0.6" : "0.1"},
               {"robot.wheels.accel_share_left", weak_left ? "0.16667" : "1.0"}});
  EXPECT_EQ(metric(out, "waypoints_reached"), 1.0);
  return {metric(out, "cross_track_rmse_m"), metric(out, "sim_time_s")};
}

TEST(EpisodeControl, SixfoldWheelLagBendsTheSeedControllerAndThePursuitControllerTracks) {
  const LagRun equal = lagRun("bearing", false, false);
  const LagRun plain = lagRun("bearing", false, true);
  const LagRun matched = lagRun("bearing", true, true);
  const LagRun pursuit = lagRun("pure_pursuit", false, true);
  std::printf(
      "cross-track / time: equal %.3f m %.1f s, plain %.3f m %.1f s, matched %.3f m %.1f s, "
      "pursuit %.3f m %.1f s\n",
      equal.cross_track_m, equal.time_s, plain.cross_track_m, plain.time_s, matched.cross_track_m,
      matched.time_s, pursuit.cross_track_m, pursuit.time_s);
  // The lag visibly bends the reference controller's path off the straight line ...
  EXPECT_GT(plain.cross_track_m, 3.0 * equal.cross_track_m);
  // ... the PI wheel loops of the pursuit controller take the lag out ...
  EXPECT_LT(pursuit.cross_track_m, 1.5 * equal.cross_track_m);
  // ... and the reference project's matching fix, as its code committed it, keeps the robot
  // nearer the line (0.100 against 0.147 m here) but takes a while: the faster wheel waits for
  // the weak one every time the drive starts, so the drive takes well over twice as long as with
  // equal motors.
  EXPECT_LT(matched.cross_track_m, 0.8 * plain.cross_track_m);
  EXPECT_GT(matched.time_s, 2.0 * equal.time_s);
}

}  // namespace
}  // namespace ab
