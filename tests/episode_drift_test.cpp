// End-to-end episode tests on the real simulator: odometry with all noise off drifts < 1 mm per
// 100 m; UMBmark recovers injected kinematic errors; unequal wheel lag bends the seed
// controller's path and its velocity-matching fix stops the re-turning that causes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/batch/episode.hpp"
#include "core/scenario/load.hpp"
#include "core/score/metrics.hpp"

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

TEST(EpisodeDrift, NoiseOffStoreRouteDriftsUnderTwoMillimetres) {
  // The seed's route (about 20 m, with the store's unequal wheel lag): wheel lag alone, with
  // exact encoders, bends the path but must not make odometry drift (facts.md).
  const EpisodeOutput out = runWith("", {{"robot.noise.enabled", "false"}});
  ASSERT_GT(metric(out, "distance_m"), 15.0);
  EXPECT_EQ(metric(out, "waypoints_reached"), 9.0);
  EXPECT_LT(metric(out, "drift_final_m"), 0.002);
  EXPECT_EQ(metric(out, "collisions"), 0.0);
}

TEST(EpisodeDrift, NoiseOnDriftsMoreThanNoiseOff) {
  const double off = metric(runWith("", {{"robot.noise.enabled", "false"}}), "drift_final_m");
  const double on = metric(runWith("", {}), "drift_final_m");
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

TEST(EpisodeControl, UnequalWheelLagBendsTheSeedControllerAndMatchingSpeedsItUp) {
  const std::vector<Override> lag = {{"robot.noise.enabled", "false"},
                                     {"robot.wheels.tau_left_s", "0.6"},
                                     {"robot.wheels.tau_right_s", "0.1"}};
  std::vector<Override> matched = lag;
  matched.push_back({"control.velocity_matching", "true"});
  const std::vector<Override> equal = {{"robot.noise.enabled", "false"},
                                       {"robot.wheels.tau_left_s", "0.1"},
                                       {"robot.wheels.tau_right_s", "0.1"}};
  const EpisodeOutput plain_out = runWith("", lag);
  const EpisodeOutput matched_out = runWith("", matched);
  const EpisodeOutput equal_out = runWith("", equal);
  // Lag bends the plain controller's path away from the route ...
  EXPECT_GT(metric(plain_out, "cross_track_rmse_m"), 1.5 * metric(equal_out, "cross_track_rmse_m"));
  // ... and the seed's fix stops the re-turning on the spot that the bending causes.
  EXPECT_LT(metric(matched_out, "sim_time_s"), 0.7 * metric(plain_out, "sim_time_s"));
  EXPECT_EQ(metric(matched_out, "waypoints_reached"), 9.0);
}

}  // namespace
}  // namespace ab
