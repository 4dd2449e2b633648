// Sense on demand in the built-in stack: the schedule enables the lidar only at its sweep times
// when the map would take the sweep (unless a consumer reads every sweep), asks whether a frame
// is useful once per camera period and enables the camera only then; and the question's two
// parts, an unseen shelf front in view (ViewCoverage::wouldSee) and a block still being
// confirmed in view.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "robot/stack/sensing_schedule.hpp"
#include "robot/stack/view_coverage.hpp"

namespace ab {
namespace {

// Records every enable() call.
class RecordingPort : public SensorPort {
 public:
  void enable(Sensor sensor, double period_s) override { calls.push_back({sensor, period_s}); }
  double time_s() const override { return 0.0; }
  EncoderReading encoders() override { return {}; }
  CompassReading compass() override { return {}; }
  const LidarScan* lidar() override { return nullptr; }
  std::vector<std::pair<Sensor, double>> calls;
};

RobotKnowledge knowledge() {
  RobotKnowledge k;
  k.robot.lidar.present = true;
  k.robot.lidar.rate_hz = 10.0;
  k.robot.camera.enabled = true;
  k.robot.camera.rate_hz = 2.0;
  return k;
}

TEST(SensingSchedule, LidarSweepsOnItsGridOnlyWhenTheMapWouldTakeTheSweep) {
  SensingSchedule s(knowledge(), false);
  RecordingPort port;
  // 10 Hz sweeps, 32 ms control steps: the sweep times fall in the steps at 0, 0.128, 0.224,
  // 0.32, 0.416, ... (the first read at or after each k / 10 s).
  std::vector<int> on_steps;
  bool on = true;  // enabled by the stack at its start
  for (int k = 0; k < 14; ++k) {
    const bool wanted = k != 4 && k != 7;  // the map would not take a sweep at 0.128 or 0.224 s
    s.beforeLidar(port, 0.032 * k, wanted);
    for (const auto& [sensor, period_s] : port.calls) {
      ASSERT_EQ(sensor, Sensor::Lidar);
      if (period_s > 0.0) {
        EXPECT_DOUBLE_EQ(period_s, 0.1);
      }
      on = period_s > 0.0;
    }
    port.calls.clear();
    if (on) on_steps.push_back(k);
  }
  // Steps 0 (t = 0), 10 (0.32 s) and 13 (0.416 s): a sweep time and wanted.
  EXPECT_EQ(on_steps, (std::vector<int>{0, 10, 13}));
}

TEST(SensingSchedule, AConsumerOfEverySweepKeepsTheLidarOn) {
  SensingSchedule s(knowledge(), true);
  RecordingPort port;
  for (int k = 0; k < 10; ++k) s.beforeLidar(port, 0.032 * k, k % 2 == 0);
  EXPECT_TRUE(port.calls.empty());
}

TEST(SensingSchedule, CameraAskedOncePerPeriodAndEnabledOnlyWhenAFrameIsUseful) {
  SensingSchedule s(knowledge(), true);
  RecordingPort port;
  int asked = 0;
  bool useful = false;
  const auto ask = [&] {
    ++asked;
    return useful;
  };
  // 0.5 s camera period, 32 ms control steps: asked at 0, 0.512, 1.024, ...
  for (int k = 0; k < 16; ++k) s.beforeCamera(port, 0.032 * k, ask);
  EXPECT_EQ(asked, 1);
  ASSERT_EQ(port.calls.size(), 1u);
  EXPECT_EQ(port.calls[0], std::make_pair(Sensor::Camera, 0.0));
  useful = true;
  for (int k = 16; k < 32; ++k) s.beforeCamera(port, 0.032 * k, ask);
  EXPECT_EQ(asked, 2);
  ASSERT_EQ(port.calls.size(), 2u);
  EXPECT_EQ(port.calls[1].first, Sensor::Camera);
  EXPECT_DOUBLE_EQ(port.calls[1].second, 0.5);
  EXPECT_EQ(s.cameraChecks(), 2);
}

TEST(SensingSchedule, BlockToConfirmInView) {
  BlockMap map(0.1);
  map.add({{2.0, 0.0, 0.6}, 1.0});                              // 0: ahead, 2 m, one sighting
  for (int k = 0; k < 5; ++k) map.add({{0.0, 2.0, 0.6}, 1.0});  // 1: to the left, confirmed
  const auto all_open = [](int) { return true; };
  const double hfov = 1.0;
  // Facing +x: block 0 is in view and unconfirmed.
  EXPECT_TRUE(blockToConfirmInView(map, {0.0, 0.0, 0.0}, 0.0, hfov, 3.0, 5, all_open));
  // Out of range, behind, or no longer a target: nothing to confirm.
  EXPECT_FALSE(blockToConfirmInView(map, {0.0, 0.0, 0.0}, 0.0, hfov, 1.5, 5, all_open));
  EXPECT_FALSE(
      blockToConfirmInView(map, {0.0, 0.0, std::numbers::pi}, 0.0, hfov, 3.0, 5, all_open));
  EXPECT_FALSE(
      blockToConfirmInView(map, {0.0, 0.0, 0.0}, 0.0, hfov, 3.0, 5, [](int i) { return i != 0; }));
  // Panned to the left the head sees block 1, which has its five sightings; with six needed it
  // is still being confirmed.
  const double left = std::numbers::pi / 2;
  EXPECT_FALSE(blockToConfirmInView(map, {0.0, 0.0, 0.0}, left, hfov, 3.0, 5, all_open));
  EXPECT_TRUE(blockToConfirmInView(map, {0.0, 0.0, 0.0}, left, hfov, 3.0, 6, all_open));
}

TEST(SensingSchedule, WouldSeeIsObservesTestWithoutMarking) {
  // One 4 m x 0.5 m unit centred at (5, 3), facing -y, on a 10 m x 4 m floor.
  StorePlan plan;
  ShelfUnit u;
  u.center_m = {5.0, 3.0};
  u.size_m = {4.0, 0.5};
  u.front_yaw_rad = -std::numbers::pi / 2;
  plan.shelves.push_back(u);
  const GridGeometry g{0.0, 0.0, 0.05, 200, 80};
  ViewCoverage v(plan, g, CameraParams{}, 2.5);
  const Pose2 facing{5.0, 1.5, std::numbers::pi / 2}, away{5.0, 1.5, -std::numbers::pi / 2};
  EXPECT_FALSE(v.wouldSee(away, 0.0));
  EXPECT_TRUE(v.wouldSee(facing, 0.0));
  EXPECT_DOUBLE_EQ(v.coverage(), 0.0);  // asking marks nothing
  v.observe(facing, 0.0);
  EXPECT_GT(v.coverage(), 0.0);
  EXPECT_FALSE(v.wouldSee(facing, 0.0));  // what that frame could see is seen now
}

}  // namespace
}  // namespace ab
