// Tests for scenarios/reference-waypoints.yaml and the waypoint heading it uses: the file loads
// with the reference project's route, controller, presets and noise; its grab waypoints put the
// preset grasp point on a block of the store; a waypoint's optional 4th element is its stop
// heading.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/scenario/load.hpp"

namespace ab {
namespace {

const std::string kFile = std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml";

TEST(ReferenceWaypoints, LoadsWithTheReferenceRouteControllerPresetsAndNoise) {
  const ScenarioSet set = loadScenario(kFile);
  ASSERT_EQ(set.configs.size(), 1u);
  const Scenario& s = set.configs.front();
  EXPECT_EQ(s.name, "reference-waypoints");
  EXPECT_EQ(s.episodes, 50);
  EXPECT_EQ(s.world.blocks.size(), 10u);  // the reference project's store
  EXPECT_EQ(s.mission.strategy, "waypoints");
  ASSERT_EQ(s.mission.waypoints.size(), 9u);
  // The reference project's actions; its ninth waypoint has none, a plain turn.
  const int actions[9] = {-1, 1, 0, 1, -1, 0, 1, 0, -1};
  for (int i = 0; i < 9; ++i) {
    const Waypoint& w = s.mission.waypoints[i];
    EXPECT_EQ(w.action, actions[i]) << i;
    EXPECT_EQ(w.heading_rad.has_value(), w.action >= 0) << i;  // every grab stop has a heading
  }
  // The turn-only waypoints are the reference project's numbers.
  EXPECT_EQ(s.mission.waypoints[0].y_m, 2.4);
  EXPECT_EQ(s.mission.waypoints[4].x_m, 7.34);
  EXPECT_EQ(s.mission.waypoints[8].y_m, 1.10);
  EXPECT_EQ(s.control.controller, std::string("bearing"));
  EXPECT_TRUE(s.control.velocity_matching);
  EXPECT_EQ(s.arm.strategy, "preset");
  // Seed-like noise: sixfold wheel lag, sway on.
  EXPECT_TRUE(s.robot.noise_enabled);
  EXPECT_TRUE(s.robot.swayActive());
  EXPECT_DOUBLE_EQ(s.robot.wheels.tau_left_s / s.robot.wheels.tau_right_s, 6.0);
  // The grasp rule is the default one: the blocks are not made easier to take.
  const ArmPhysicsParams nominal;
  EXPECT_EQ(s.arm_physics.grasp_tolerance_m, nominal.grasp_tolerance_m);
  EXPECT_EQ(s.arm_physics.min_finger_contact_m, nominal.min_finger_contact_m);
}

// Each grab waypoint, taken from the reference project's odometry frame to the world (start pose,
// distances scaled by true / believed wheel radius), puts the base at the middle of its block's
// grasp window: the preset's grasp point (base_link, `aislebench arm fk` of grab_high / grab_low;
// the torso only moves it up and down) less the window's centre offset (along, left; measured by
// running the grasp on a 2 mm grid of base poses, see the scenario file) lands within 1 mm of a
// block centre on that preset's board.
TEST(ReferenceWaypoints, GrabWaypointsStandInTheMiddleOfAGraspWindow) {
  const Scenario s = loadScenario(kFile).configs.front();
  EXPECT_EQ(s.arm.torso_m, 0.315);  // the height the windows were measured at
  const double scale = s.robot.base.wheel_radius_m / s.odometry.wheel_radius_m;
  for (const Waypoint& w : s.mission.waypoints) {
    if (w.action < 0) continue;
    const bool high = w.action == 1;
    // The base stands at the window's centre w, so the block is at base + g - w.
    const double gx = high ? 0.480206 + 0.0082 : 0.426984 - 0.0058;
    const double gy = high ? 0.815648 + 0.0448 : 0.708655 + 0.0134;
    const double bz = high ? 1.075 : 0.575;
    const Pose2& start = s.robot.start;
    const double yaw = start.yaw_rad + *w.heading_rad;
    const double x = start.x_m + scale * w.x_m + std::cos(yaw) * gx - std::sin(yaw) * gy;
    const double y = start.y_m + scale * w.y_m + std::sin(yaw) * gx + std::cos(yaw) * gy;
    double nearest = 1e9;
    for (const Block& b : s.world.blocks) {
      if (std::abs(b.center_m[2] - bz) < 0.01)
        nearest = std::min(nearest, std::hypot(b.center_m[0] - x, b.center_m[1] - y));
    }
    EXPECT_LT(nearest, 0.001) << "waypoint [" << w.x_m << ", " << w.y_m << "]";
  }
}

std::string withWaypoints(const std::string& list) {
  return "mission:\n  strategy: waypoints\n  waypoints: " + list + "\n";
}

TEST(WaypointHeading, FourthElementIsTheStopHeading) {
  const ScenarioSet set =
      loadScenarioText(withWaypoints("[[1, 2], [3, 4, 1], [5, 6, -1, -3.14159]]"), "t.yaml");
  const std::vector<Waypoint>& w = set.configs.front().mission.waypoints;
  ASSERT_EQ(w.size(), 3u);
  EXPECT_FALSE(w[0].heading_rad.has_value());
  EXPECT_FALSE(w[1].heading_rad.has_value());
  ASSERT_TRUE(w[2].heading_rad.has_value());
  EXPECT_EQ(*w[2].heading_rad, -3.14159);
  EXPECT_EQ(w[2].action, -1);
}

TEST(WaypointHeading, HeadingChangesTheDigestOnlyWhenGiven) {
  const std::string a = loadScenarioText(withWaypoints("[[1, 2, 1]]"), "t.yaml").digest;
  const std::string b = loadScenarioText(withWaypoints("[[1, 2, 1]]"), "t.yaml").digest;
  const std::string c = loadScenarioText(withWaypoints("[[1, 2, 1, 0]]"), "t.yaml").digest;
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(WaypointHeading, BadWaypointsAreInputErrors) {
  EXPECT_THROW(loadScenarioText(withWaypoints("[[1, 2, 1, 0, 5]]"), "t.yaml"), InputError);
  EXPECT_THROW(loadScenarioText(withWaypoints("[[1, 2, 1, 7]]"), "t.yaml"), InputError);  // > 2π
  EXPECT_THROW(loadScenarioText(withWaypoints("[[1, 2, 1, north]]"), "t.yaml"), InputError);
}

}  // namespace
}  // namespace ab
