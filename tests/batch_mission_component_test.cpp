// Missions as components: a mission registered in code, with its own parameters, sets the
// episode's runs, where each starts and the route the built-in stack drives in each; unknown
// missions and mission parameters are load errors naming the registered ones; what a mission
// needs is checked at load, where a mission whose factory throws is an error naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

// mission.params: legs (runs), length_m (each leg straight ahead of the run's start),
// back_to_mark (1: the robot is put back on its start before each leg), needs_camera, fail.
class StraightLegs final : public Mission {
 public:
  explicit StraightLegs(const MissionContext& k)
      : legs_(static_cast<int>(k.params.get("legs"))),
        length_m_(k.params.get("length_m")),
        back_to_mark_(k.params.get("back_to_mark") != 0.0),
        needs_camera_(k.params.get("needs_camera") != 0.0) {
    if (k.params.get("fail") != 0.0) throw std::runtime_error("no legs today");
  }
  MissionProtocol protocol() const override {
    MissionProtocol p;
    p.runs = legs_;
    p.back_to_mark = back_to_mark_;
    p.needs_camera = needs_camera_;
    return p;
  }
  std::vector<RoutePoint> route(const RunStart&) const override {
    return {RoutePoint{{length_m_, 0.0}, true}};
  }
  std::string runLabel(const RunStart& run) const override {
    return "leg " + std::to_string(run.index + 1) + " of " + std::to_string(run.count);
  }

 private:
  int legs_;
  double length_m_;
  bool back_to_mark_, needs_camera_;
};

class MissionComponent : public ::testing::Test {
 protected:
  MissionComponent() : components_(componentsWithBuiltins()) {
    components_.missions.add(
        {"straight_legs",
         "straight legs ahead of each run's start (test)",
         {{"legs", "", 2.0, 1.0, 10.0, "runs"},
          {"length_m", "m", 1.0, 0.1, 5.0, "leg length"},
          {"back_to_mark", "", 0.0, 0.0, 1.0, "1: put back on the start before each leg"},
          {"needs_camera", "", 0.0, 0.0, 1.0, "1: the mission needs the head camera"},
          {"fail", "", 0.0, 0.0, 1.0, "1: the factory throws"}},
         [](const MissionContext& k) { return std::make_unique<StraightLegs>(k); }});
  }
  ScenarioSet load(const std::string& mission) {
    LoadOptions options;
    options.components = &components_;
    return loadScenarioText("base: " AB_SOURCE_DIR "/scenarios/umbmark.yaml\n"
                            "robot: {noise: {enabled: false}}\n"
                            "mission:\n" + mission,
                            "t.yaml", options);
  }
  EpisodeOutput run(const std::string& mission) {
    return runEpisode(load(mission).configs.at(0), 0, 0, true);
  }
  static double metric(const EpisodeRow& row, const char* name) {
    return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
  }
  static bool hasEvent(const EpisodeTrace& trace, const std::string& text) {
    for (const std::string& e : trace.events)
      if (e.find(text) != std::string::npos) return true;
    return false;
  }
  Components components_;
};

TEST_F(MissionComponent, ItsRunsAndRoutesAreWhatTheStackDrives) {
  // One leg: what the stack drives for a 1.5 m route (it coasts a little past a stop).
  const EpisodeOutput one = run("  strategy: straight_legs\n  params: {legs: 1, length_m: 1.5}\n");
  ASSERT_EQ(one.row.status, EpisodeStatus::Ok) << one.row.message;
  const double leg_m = metric(one.row, "distance_m");
  EXPECT_GT(leg_m, 1.4);
  EXPECT_LT(leg_m, 2.0);
  const EpisodeOutput out =
      run("  strategy: straight_legs\n  params: {legs: 3, length_m: 1.5}\n");
  ASSERT_EQ(out.row.status, EpisodeStatus::Ok) << out.row.message;
  // Three legs one after the other, each ahead of where the last one ended.
  EXPECT_EQ(metric(out.row, "waypoints_reached"), 3.0);
  EXPECT_NEAR(metric(out.row, "distance_m"), 3 * leg_m, 0.1);
  for (const char* label : {"leg 1 of 3", "leg 2 of 3", "leg 3 of 3"})
    EXPECT_TRUE(hasEvent(out.trace, label)) << label;
  EXPECT_FALSE(hasEvent(one.trace, "leg 2"));
  const Pose2 start = out.trace.truth.front().pose;
  const Pose2 end = out.trace.truth.back().pose;
  EXPECT_NEAR(std::hypot(end.x_m - start.x_m, end.y_m - start.y_m), 3 * leg_m, 0.1);
}

TEST_F(MissionComponent, ARunThatStartsFromTheMarkIsPutBackOnIt) {
  const EpisodeOutput one = run("  strategy: straight_legs\n  params: {legs: 1, length_m: 1.5}\n");
  const double leg_m = metric(one.row, "distance_m");
  const EpisodeOutput out = run(
      "  strategy: straight_legs\n  params: {legs: 2, length_m: 1.5, back_to_mark: 1}\n");
  ASSERT_EQ(out.row.status, EpisodeStatus::Ok) << out.row.message;
  EXPECT_EQ(metric(out.row, "waypoints_reached"), 2.0);
  EXPECT_NEAR(metric(out.row, "distance_m"), 2 * leg_m, 0.1);
  // Both legs end one leg ahead of the one mark.
  const Pose2 start = out.trace.truth.front().pose;
  const Pose2 end = out.trace.truth.back().pose;
  EXPECT_NEAR(std::hypot(end.x_m - start.x_m, end.y_m - start.y_m), leg_m, 0.1);
}

TEST_F(MissionComponent, UnknownMissionsAndParametersAreLoadErrors) {
  try {
    load("  strategy: wander\n");
    FAIL() << "an unknown mission loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mission.strategy");
    EXPECT_EQ(e.line(), 4);
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown mission 'wander'"), std::string::npos) << what;
    for (const char* known : {"waypoints", "square", "autonomous", "plan_queries", "straight_legs"})
      EXPECT_NE(what.find(known), std::string::npos) << known << ": " << what;
  }
  try {
    load("  strategy: straight_legs\n  params: {lenght_m: 2}\n");
    FAIL() << "an unknown mission parameter loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mission.params.lenght_m");
  }
}

TEST_F(MissionComponent, WhatTheMissionNeedsIsCheckedAtLoad) {
  try {
    load("  strategy: straight_legs\n  params: {needs_camera: 1}\n");
    FAIL() << "a mission that needs the camera loaded without one";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "robot.sensors.camera.enabled");
    EXPECT_NE(std::string(e.what()).find("mission 'straight_legs' needs it"), std::string::npos)
        << e.what();
  }
  try {
    load("  strategy: straight_legs\n  params: {fail: 1}\n");
    FAIL() << "a mission whose factory throws loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mission.strategy");
    EXPECT_NE(std::string(e.what()).find("mission 'straight_legs': no legs today"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ab
