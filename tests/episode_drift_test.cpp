// End-to-end episode tests on the real simulator: odometry with all noise off is exact to
// < 1 mm per 100 m; UMBmark recovers injected kinematic errors; unequal wheel lag bends the
// seed controller's path and its velocity-matching fix straightens it.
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

TEST(EpisodeDrift, NoiseOffNominalKinematicsDriftsUnderOneMillimetrePer100m) {
  // The seed's route through the store (about 30 m with its turns on the spot).
  const EpisodeOutput out = runWith("", {{"robot.noise.enabled", "false"}});
  const double distance = metric(out, "distance_m");
  ASSERT_GT(distance, 20.0);
  EXPECT_LT(metric(out, "drift_per_100m_m"), 0.001)
      << "drift " << metric(out, "drift_final_m") << " m over " << distance << " m";
}

TEST(EpisodeDrift, NoiseOffSquaresDriftUnderOneMillimetrePer100m) {
  const EpisodeOutput out = runWith(kUmbmark, {{"robot.noise.enabled", "false"},
                                               {"robot.base.wheel_diameter_ratio", "1"},
                                               {"robot.base.track_scale", "1"}});
  ASSERT_GT(metric(out, "distance_m"), 150.0);
  EXPECT_LT(metric(out, "drift_per_100m_m"), 0.001);
  EXPECT_NEAR(metric(out, "umbmark_ed"), 1.0, 2e-5);
  EXPECT_NEAR(metric(out, "umbmark_eb"), 1.0, 1e-4);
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

TEST(EpisodeControl, UnequalWheelLagBendsTheSeedControllerAndMatchingStraightensIt) {
  const std::vector<Override> lag = {{"robot.noise.enabled", "false"},
                                     {"robot.wheels.tau_left_s", "0.6"},
                                     {"robot.wheels.tau_right_s", "0.1"}};
  std::vector<Override> matched = lag;
  matched.push_back({"control.velocity_matching", "true"});
  std::vector<Override> equal = {{"robot.noise.enabled", "false"},
                                 {"robot.wheels.tau_left_s", "0.1"},
                                 {"robot.wheels.tau_right_s", "0.1"}};
  const double plain_ct = metric(runWith("", lag), "cross_track_rmse_m");
  const double matched_ct = metric(runWith("", matched), "cross_track_rmse_m");
  const double equal_ct = metric(runWith("", equal), "cross_track_rmse_m");
  EXPECT_GT(plain_ct, 1.5 * matched_ct) << "plain " << plain_ct << " matched " << matched_ct;
  EXPECT_GT(plain_ct, 1.5 * equal_ct) << "plain " << plain_ct << " equal lag " << equal_ct;
}

}  // namespace
}  // namespace ab
