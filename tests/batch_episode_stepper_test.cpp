// Stepping an episode from outside (sim/episode/episode_stepper): the agent as the stack's
// controller, driven with the built-in bearing controller's commands, gives the batch's row of
// that episode byte for byte; the agent as the whole program sees its sensors and the truth
// counters; a reset mid-episode ends it; stepping an ended episode is an error.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "batch/results/result_csv.hpp"
#include "robot/stack/bearing_controller.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/episode_stepper.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

// The reference waypoint run cut to its first two waypoints (one grab), 3 episodes.
ScenarioSet shortRun(const Components& components, const std::string& extra) {
  LoadOptions options;
  options.components = &components;
  return loadScenarioText("base: " AB_SOURCE_DIR
                          "/scenarios/reference-waypoints.yaml\n"
                          "episodes: 3\nmission:\n  waypoints: [[0, 2.4, -1], "
                          "[1.1481, 2.5427, 1, 0]]\n" +
                              extra,
                          "short.yaml", options);
}

TEST(EpisodeStepper, AControllerAgentGivesTheBatchRow) {
  Components components = componentsWithBuiltins();
  EpisodeStepper stepper(components);
  const ScenarioSet stepped = shortRun(components, "control: {controller: env_agent}\n");
  const ScenarioSet batch = shortRun(components, "");
  BearingController bearing(stepped.configs[0].control);
  ASSERT_TRUE(stepper.reset(stepped, 0, 1));
  int steps = 0;
  for (;;) {
    const AgentObservation& o = stepper.observation();
    ASSERT_TRUE(o.control.has_value());
    if (o.new_segment) bearing.beginSegment();
    ++steps;
    if (!stepper.step(bearing.step(*o.control))) break;
  }
  ASSERT_TRUE(stepper.row().has_value());
  const EpisodeRow want = runEpisode(batch.configs[0], 0, 1, false).row;
  EXPECT_GT(steps, 100);
  EXPECT_EQ(resultCsv(stepped, {*stepper.row()}), resultCsv(batch, {want}));
  EXPECT_THROW(stepper.step({0.0, 0.0}), std::logic_error);
}

TEST(EpisodeStepper, AProgramAgentSeesItsSensorsAndAResetEndsTheEpisode) {
  Components components = componentsWithBuiltins();
  EpisodeStepper stepper(components);
  const ScenarioSet set = shortRun(components, "program: {name: env_agent}\n");
  ASSERT_TRUE(stepper.reset(set, 0, 0));
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(stepper.step({3.0, 3.0}));
  const AgentObservation& o = stepper.observation();
  EXPECT_FALSE(o.control.has_value());
  EXPECT_NEAR(o.t_s, 50 * set.configs[0].sim.control_step_s, 1e-9);
  EXPECT_GT(o.encoders.left_rad, 0.5);
  EXPECT_GT(o.odometry.x_m, 0.1);  // forward, in its own dead reckoning
  EXPECT_FALSE(o.lidar_ranges_m.empty());
  EXPECT_EQ(o.blocks_in_basket, 0);
  // A new episode while one runs: the running one ends, the new one starts at t = 0.
  ASSERT_TRUE(stepper.reset(set, 0, 2));
  EXPECT_EQ(stepper.observation().t_s, 0.0);
}

TEST(EpisodeStepper, AScenarioWithoutTheAgentIsRefused) {
  Components components = componentsWithBuiltins();
  EpisodeStepper stepper(components);
  EXPECT_THROW(stepper.reset(shortRun(components, ""), 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ab
