// The world model's map updates: a sweep is added to the occupancy grid only once the believed
// pose has moved mapping.update_min_d_m or turned mapping.update_min_a_rad since the last sweep
// added (the first sweep always is); 0 and 0 add every sweep; none once mapping is over.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "robot/stack/world_model.hpp"
#include "sim/episode/robot_knowledge_builder.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

// The built-in store with the lidar map on and the given update thresholds.
Scenario mappingScenario(const std::string& min_d, const std::string& min_a) {
  LoadOptions options;
  options.overrides = {{"mapping.enabled", "true"},
                       {"mapping.update_min_d_m", min_d},
                       {"mapping.update_min_a_rad", min_a}};
  return loadScenarioText(std::string(builtinGroceryYaml()), "grocery.yaml", options).configs[0];
}

// One beam straight ahead along the base's x axis hitting at 1 m, from a sensor at the base's
// origin: the hit cell is 1 m ahead of the believed pose.
LidarScan oneBeam() {
  LidarScan scan;
  scan.range_min_m = 0.05;
  scan.range_max_m = 5.0;
  scan.ranges_m = {1.0};
  return scan;
}

// The log-odds of the cell holding (x, y) in the world frame.
double logOdds(const WorldModel& model, double x_m, double y_m) {
  const OccupancyGrid& map = *model.map();
  return map.value(map.geometry().cellX(x_m), map.geometry().cellY(y_m));
}

// What the robot is told, with its start (the odometry frame's origin) at `start`.
RobotKnowledge knowledgeAt(const Scenario& s, const Pose2& start) {
  RobotKnowledge k = robotKnowledge(s);
  k.start = start;
  return k;
}

class WorldModelUpdates : public ::testing::Test {
 protected:
  // A start in open floor near the store's entrance, facing +x.
  const Pose2 start_{0.0, -1.0, 0.0};
  const LidarScan scan_ = oneBeam();
};

TEST_F(WorldModelUpdates, SweepsAtRestAreAddedOnce) {
  const Scenario s = mappingScenario("0.1", "0.1");
  const RobotKnowledge k = knowledgeAt(s, start_);
  const StackSettings settings = stackSettings(s);
  WorldModel model(k, settings, 1);
  for (int k = 0; k < 5; ++k) model.update({}, &scan_);
  EXPECT_DOUBLE_EQ(logOdds(model, 1.0, -1.0), s.mapping.logodds.occ);
}

TEST_F(WorldModelUpdates, ZeroThresholdsAddEverySweep) {
  const Scenario s = mappingScenario("0", "0");
  const RobotKnowledge k = knowledgeAt(s, start_);
  const StackSettings settings = stackSettings(s);
  WorldModel model(k, settings, 1);
  for (int k = 0; k < 3; ++k) model.update({}, &scan_);
  EXPECT_DOUBLE_EQ(logOdds(model, 1.0, -1.0), 3.0 * s.mapping.logodds.occ);
}

// Once nothing will read the map (the autonomous mission's exploration is over) the stack says
// so and the map takes no sweep, not even a newsworthy one.
TEST_F(WorldModelUpdates, NoSweepIsAddedWhenMappingIsOver) {
  const Scenario s = mappingScenario("0", "0");
  const RobotKnowledge k = knowledgeAt(s, start_);
  const StackSettings settings = stackSettings(s);
  WorldModel model(k, settings, 1);
  model.update({}, &scan_);
  model.update({}, &scan_, false);
  model.update({0.5, 0.0, 0.0}, &scan_, false);
  EXPECT_DOUBLE_EQ(logOdds(model, 1.0, -1.0), s.mapping.logodds.occ);
  EXPECT_DOUBLE_EQ(logOdds(model, 1.5, -1.0), 0.0);
  EXPECT_FALSE(model.map()->observed(model.map()->geometry().cellX(1.5),
                                     model.map()->geometry().cellY(-1.0)));
}

TEST_F(WorldModelUpdates, MovingPastTheDistanceAddsTheSweep) {
  const Scenario s = mappingScenario("0.1", "0.1");
  const RobotKnowledge k = knowledgeAt(s, start_);
  const StackSettings settings = stackSettings(s);
  WorldModel model(k, settings, 1);
  model.update({}, &scan_);  // hit at x = 1.0
  // 0.06 m ahead: below the threshold, so the sweep (hit at 1.06) is not added.
  model.update({0.06, 0.0, 0.0}, &scan_);
  EXPECT_DOUBLE_EQ(logOdds(model, 1.06, -1.0), 0.0);
  // 0.125 m from the last sweep added: added, the hit is at x = 1.125.
  model.update({0.125, 0.0, 0.0}, &scan_);
  EXPECT_DOUBLE_EQ(logOdds(model, 1.125, -1.0), s.mapping.logodds.occ);
}

TEST_F(WorldModelUpdates, TurningPastTheAngleAddsTheSweep) {
  const Scenario s = mappingScenario("0.1", "0.1");
  const RobotKnowledge k = knowledgeAt(s, start_);
  const StackSettings settings = stackSettings(s);
  WorldModel model(k, settings, 1);
  model.update({}, &scan_);
  const double hit_x = std::cos(0.3), hit_y = -1.0 + std::sin(0.3);
  model.update({0.0, 0.0, 0.05}, &scan_);  // below 0.1 rad: not added
  model.update({0.0, 0.0, 0.3}, &scan_);   // 0.3 rad from the last sweep added
  EXPECT_DOUBLE_EQ(logOdds(model, hit_x, hit_y), s.mapping.logodds.occ);
}

TEST_F(WorldModelUpdates, NoSweepNoUpdate) {
  const Scenario s = mappingScenario("0", "0");
  const RobotKnowledge k = knowledgeAt(s, start_);
  const StackSettings settings = stackSettings(s);
  WorldModel model(k, settings, 1);
  model.update({}, nullptr);
  EXPECT_DOUBLE_EQ(logOdds(model, 1.0, -1.0), 0.0);
}

}  // namespace
}  // namespace ab
