// End-to-end on the real simulator: the reference project's route
// (scenarios/reference-waypoints.yaml) under its sixfold wheel lag and sway comes to rest at every
// grab waypoint on its pose within the stop tolerances, and with tight stops its grab poses take
// all six blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

const std::string kFile = std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml";

double metric(const EpisodeOutput& out, std::string_view name) {
  return out.row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
}

// The odometry trace's pose at time t_s (it holds one pose per control step).
Pose2 odometryAt(const EpisodeTrace& trace, double t_s) {
  for (const StampedPose2& p : trace.odometry)
    if (p.t_s >= t_s - 1e-6) return p.pose;
  return trace.odometry.back().pose;
}

// The shipped scenario with `sets` applied.
Scenario seedScenario(const std::vector<Override>& sets = {}) {
  LoadOptions options;
  options.overrides = sets;
  return loadScenario(kFile, options).configs.front();
}

TEST(ReferenceWaypointsEpisode, EveryGrabStopEndsOnItsPoseWithinTheTolerances) {
  const Scenario s = seedScenario();
  const EpisodeOutput out = runEpisode(s, 0, 0, true);
  ASSERT_EQ(out.row.status, EpisodeStatus::Ok) << out.row.message;
  EXPECT_EQ(metric(out, "waypoints_reached"), 9.0);
  EXPECT_EQ(metric(out, "grasp_attempts"), 6.0);  // one per grab waypoint
  EXPECT_EQ(metric(out, "collisions"), 0.0);
  int grab_stops = 0;
  for (const std::string& line : out.trace.events) {
    double t_s = 0.0;
    int point = -1;
    if (std::sscanf(line.c_str(), "%lf stopped at point %d", &t_s, &point) != 2) continue;
    const Waypoint& w = s.mission.waypoints.at(static_cast<std::size_t>(point));
    if (!w.heading_rad) continue;
    ++grab_stops;
    // The trace's odometry is in the world through the start pose (yaw 0 here).
    const Pose2 belief = odometryAt(out.trace, t_s);
    const double x = belief.x_m - s.robot.start.x_m, y = belief.y_m - s.robot.start.y_m;
    EXPECT_LT(std::hypot(x - w.x_m, y - w.y_m), s.control.stop_position_tolerance_m)
        << "point " << point;
    EXPECT_LT(std::abs(wrapAngle(belief.yaw_rad - *w.heading_rad)),
              s.control.stop_heading_tolerance_rad)
        << "point " << point;
  }
  EXPECT_EQ(grab_stops, 6);
}

TEST(ReferenceWaypointsEpisode, TightStopsTakeAllSixBlocks) {
  // The grab poses themselves, with rigid tyres: the odometry's drift from the load moving
  // between the wheels in the turns (a few cm over the route) is not the route's error.
  const EpisodeOutput out =
      runEpisode(seedScenario({{"control.stop_position_tolerance_m", "0.005"},
                               {"control.stop_heading_tolerance_rad", "0.003"},
                               {"robot.base.rolling_radius_stiffness_n_per_m", "0"}}),
                 0, 0, false);
  ASSERT_EQ(out.row.status, EpisodeStatus::Ok) << out.row.message;
  EXPECT_EQ(metric(out, "blocks_collected"), 6.0);
  EXPECT_EQ(metric(out, "grasp_failures"), 0.0);
}

}  // namespace
}  // namespace ab
