// RobotProgram, the whole robot software as a component: a program registered in code runs the
// waypoint scenario through the episode API; bad program names and parameters are load errors;
// a throwing program is an error row naming it; sensors sample at the periods a program
// enables them with, and a disabled one is never computed; the named random streams keep the
// built-in stack's old seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "batch/runner/batch_runner.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

// A program that drives straight ahead at a set wheel speed, counting what its sensors give.
// program.params: speed_rad_s, lidar_period_s (0 = lidar off), read_unenabled (1 = read the
// compass without enabling it), throw_at_s (throw once time passes it; 0 = never).
struct Counts {
  int steps = 0, sweeps = 0, frames = 0;
};
class StraightAhead final : public RobotProgram {
 public:
  StraightAhead(const ProgramContext& c, Counts* counts)
      : k_(c.knowledge), p_(c.params), counts_(counts), draw_(c.random.stream("straight_ahead")) {}
  void begin(SensorPort& sensors, const RunStart&) override {
    sensors.enable(Sensor::Encoders, k_.control_step_s);
    if (p_.get("lidar_period_s") > 0.0) sensors.enable(Sensor::Lidar, p_.get("lidar_period_s"));
    start_ = sensors.encoders();
  }
  void step(SensorPort& sensors, CommandSink& out) override {
    const EncoderReading e = sensors.encoders();
    if (p_.get("read_unenabled") > 0.0) sensors.compass();
    if (p_.get("throw_at_s") > 0.0 && e.t_s > p_.get("throw_at_s"))
      throw std::runtime_error("lost its way");
    ++counts_->steps;
    if (sensors.lidar()) ++counts_->sweeps;
    if (sensors.camera()) ++counts_->frames;
    travelled_m_ = 0.5 * (e.left_rad - start_.left_rad + e.right_rad - start_.right_rad) *
                   k_.robot.odometry.wheel_radius_m;
    const double v = p_.get("speed_rad_s");
    out.setWheels({v, v});
    if (travelled_m_ > 1.0) out.setWheels({});
    out.log("draw " + std::to_string(draw_.next() % 1000));
  }
  bool finished() const override { return travelled_m_ > 1.0; }
  void report(StepReport& out) const override {
    out.odometry_pose = Pose2{travelled_m_, 0.0, 0.0};
    out.world_pose = k_.start.compose(*out.odometry_pose);
  }

 private:
  const RobotKnowledge& k_;
  const ComponentParams& p_;
  Counts* counts_;
  Rng draw_;
  EncoderReading start_;
  double travelled_m_ = 0.0;
};

class RobotProgramTest : public ::testing::Test {
 protected:
  RobotProgramTest() : components_(componentsWithBuiltins()) {
    components_.programs.add(
        {"straight_ahead",
         "drives 1 m straight ahead (test)",
         {{"speed_rad_s", "rad/s", 3.0, 0.0, 10.0, "wheel speed"},
          {"lidar_period_s", "s", 0.0, 0.0, 10.0, "lidar sampling period, 0 = off"},
          {"read_unenabled", "", 0.0, 0.0, 1.0, "read the compass without enabling it"},
          {"throw_at_s", "s", 0.0, 0.0, 100.0, "throw after this time, 0 = never"}},
         [this](const ProgramContext& c) { return std::make_unique<StraightAhead>(c, &counts_); }});
  }
  ScenarioSet load(const std::string& extra) {
    LoadOptions options;
    options.components = &components_;
    return loadScenarioText("base: " AB_SOURCE_DIR "/scenarios/reference-waypoints.yaml\n"
                            "episodes: 2\nsim: {max_time_s: 60}\n" + extra,
                            "t.yaml", options);
  }
  EpisodeRow run(const std::string& extra) {
    counts_ = {};
    const ScenarioSet set = load(extra);
    return runEpisode(set.configs.at(0), 0, 0, false).row;
  }
  static double metric(const EpisodeRow& row, const char* name) {
    return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
  }

  Components components_;
  Counts counts_;
};

TEST_F(RobotProgramTest, AProgramRegisteredInCodeRunsTheEpisode) {
  const EpisodeRow row = run("program: {name: straight_ahead}\n");
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  EXPECT_GT(metric(row, "distance_m"), 0.9);
  EXPECT_LT(metric(row, "distance_m"), 1.5);
  // It does not report waypoints: not measured, not zero.
  EXPECT_TRUE(std::isnan(metric(row, "waypoints_reached")));
  // Its odometry is scored against the truth like the built-in stack's.
  EXPECT_TRUE(std::isfinite(metric(row, "drift_final_m")));
  EXPECT_GT(counts_.steps, 10);
}

TEST_F(RobotProgramTest, ADisabledSensorIsNeverComputedAndAPeriodIsKept) {
  run("program: {name: straight_ahead}\n");
  EXPECT_EQ(counts_.sweeps, 0) << "the lidar was never enabled";
  EXPECT_EQ(counts_.frames, 0) << "the camera is off in this scenario";
  const EpisodeRow row = run("program: {name: straight_ahead, params: {lidar_period_s: 0.5}}\n");
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  const double t_s = metric(row, "sim_time_s");
  // One sweep at once, then one per 0.5 s (the lidar's own rate is 10 Hz).
  EXPECT_NEAR(counts_.sweeps, 1 + std::floor(t_s / 0.5), 1.0) << t_s;
  // A period shorter than a sweep takes is the lidar's own rate.
  run("program: {name: straight_ahead, params: {lidar_period_s: 0.01}}\n");
  EXPECT_NEAR(counts_.sweeps, 1 + std::floor(t_s * 10.0), 2.0);
}

TEST_F(RobotProgramTest, ReadingADisabledSensorIsTheProgramsErrorRow) {
  const EpisodeRow row = run("program: {name: straight_ahead, params: {read_unenabled: 1}}\n");
  EXPECT_EQ(row.status, EpisodeStatus::Error);
  EXPECT_NE(row.message.find("robot program 'straight_ahead'"), std::string::npos) << row.message;
  EXPECT_NE(row.message.find("compass was read while disabled"), std::string::npos)
      << row.message;
}

TEST_F(RobotProgramTest, AThrowingProgramIsAnErrorRowAndTheBatchGoesOn) {
  const ScenarioSet set = load("program: {name: straight_ahead, params: {throw_at_s: 0.5}}\n");
  const BatchResult result = runBatch(set, runEpisode, {});
  ASSERT_EQ(result.rows.size(), 2u);
  for (const EpisodeRow& row : result.rows) {
    EXPECT_EQ(row.status, EpisodeStatus::Error);
    EXPECT_EQ(row.message, "robot program 'straight_ahead': lost its way");
  }
}

TEST_F(RobotProgramTest, UnknownProgramsAndParametersAreLoadErrors) {
  try {
    load("program:\n  name: straight_ahaed\n");
    FAIL() << "an unknown program loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "program.name");
    EXPECT_NE(std::string(e.what()).find("registered: builtin_stack, webots, straight_ahead"),
              std::string::npos)
        << e.what();
  }
  try {
    load("program: {name: straight_ahead, params: {sped_rad_s: 2}}\n");
    FAIL() << "an unknown parameter loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "program.params.sped_rad_s");
  }
}

TEST_F(RobotProgramTest, TheProgramsOwnStreamIsTheSameWhateverElseDraws) {
  // The built-in stack's streams keep the seeds they had as positional draws: ik, particle
  // filter, planner, explorer, plan queries were the 1st..5th numbers of the Stack stream.
  const std::uint64_t seed = 0x5eed;
  Rng positional(seed, Stream::Stack);
  const RandomStreams streams(seed);
  for (const char* name : {"ik", "particle_filter", "planner", "explorer", "plan_queries"})
    EXPECT_EQ(streams.seed(name), positional.next()) << name;
  EXPECT_NE(streams.seed("straight_ahead"), streams.seed("straight_ahead2"));
  EXPECT_EQ(streams.seed("straight_ahead"), RandomStreams(seed).seed("straight_ahead"));
  EXPECT_NE(streams.seed("straight_ahead"), RandomStreams(seed + 1).seed("straight_ahead"));
}

}  // namespace
}  // namespace ab
