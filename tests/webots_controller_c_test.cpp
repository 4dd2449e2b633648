// The Webots controller library (webots/controller) as a C controller uses it, against the
// test-only fake episode: the lockstep and the end of the episode, failures (unknown device,
// Supervisor, started outside aislebench), motor commands and clamping, sensors before and
// after their first sample, the lidar's order and point cloud, the camera, the display, custom
// data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "tests/webots/webots_fake_episode.hpp"

namespace {

using abwb_test::FakeOptions;
using abwb_test::FakeRun;

FakeRun run(const std::string& mode, FakeOptions options = {}) {
  return abwb_test::run_fake_episode({AB_WEBOTS_C_CONTROLLER, mode}, options);
}

// The value after "key " on the line starting with it.
std::string field(const FakeRun& r, const std::string& key) {
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(key + " ", 0) == 0) return line.substr(key.size() + 1);
  }
  ADD_FAILURE() << "no line '" << key << "' in:\n" << r.output;
  return "";
}

TEST(WebotsControllerC, StepReturnsMinusOneOnceTheEpisodeEnds) {
  FakeOptions options;
  options.steps = 5;
  const FakeRun r = run("steps", options);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.steps_served, 5);
  EXPECT_EQ(field(r, "steps"), "4");  // the fifth step is the one that returns -1
  EXPECT_EQ(field(r, "time"), "0.160");
  EXPECT_EQ(field(r, "again"), "-1");  // and every step after it
  EXPECT_EQ(r.step_ms, (std::vector<int>{32, 32, 32, 32, 32}));
}

TEST(WebotsControllerC, UnknownDeviceFailsTheEpisodeNamingIt) {
  const FakeRun r = run("unknown");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.fail_message, "the robot has no device named 'no_such_device'");
  EXPECT_NE(r.output.find("no device named 'no_such_device'"), std::string::npos);
}

TEST(WebotsControllerC, SupervisorIsRefused) {
  const FakeRun r = run("supervisor");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.fail_message,
            "the robot's software may not read the simulator's truth (Supervisor refused)");
}

TEST(WebotsControllerC, RefusesToStartOutsideAislebench) {
  const std::string command =
      std::string("env -u AISLEBENCH_WEBOTS_CHANNEL ") + AB_WEBOTS_C_CONTROLLER + " steps 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(output.find("runs inside aislebench episodes only"), std::string::npos) << output;
}

TEST(WebotsControllerC, MotorCommandsLastValueWinsAndClampAsWebots) {
  const FakeRun r = run("motors");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(r.commands.size(), 2u);
  const int arm = r.device("arm_1_joint"), wheel = r.device("wheel_left_joint");
  const int finger = r.device("gripper_left_finger_joint");
  EXPECT_EQ(r.commands[0][arm].target_position, 1.5);
  EXPECT_EQ(r.commands[0][arm].velocity, 1.95);  // 100 clamped to maxVelocity
  EXPECT_EQ(r.commands[0][wheel].target_position, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.commands[0][wheel].velocity, -3.0);
  EXPECT_EQ(r.commands[0][finger].velocity, 0.05);      // the negative speed limit was refused
  EXPECT_EQ(r.commands[1][arm].target_position, 2.68);  // clipped to the soft limit
  EXPECT_EQ(r.commands[1][wheel].velocity, -10.1523);
  EXPECT_EQ(field(r, "max_velocity"), "1.95");
  EXPECT_EQ(field(r, "min_position"), "0.07");
  EXPECT_EQ(field(r, "max_position"), "2.68");
  EXPECT_EQ(field(r, "type"), "0 1");
  EXPECT_EQ(field(r, "node_type"), "1");
  EXPECT_EQ(field(r, "sensor"), "arm_1_joint_sensor");
  EXPECT_EQ(field(r, "target"), "2.68");
  EXPECT_EQ(field(r, "velocity"), "-10.1523");
  EXPECT_NE(r.output.find("Warning: wb_motor_set_velocity()"), std::string::npos);
  EXPECT_NE(r.output.find("negative 'velocity' argument in position control"), std::string::npos);
}

TEST(WebotsControllerC, SensorsAreNanBeforeTheirFirstSampleThenRead) {
  const FakeRun r = run("sensors");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(field(r, "before"), "1 1 1");
  EXPECT_EQ(field(r, "after1"), "1 0.032");  // enabled at 64 ms: nothing yet at 32 ms
  EXPECT_EQ(field(r, "compass"), "0.032 1 0");
  EXPECT_EQ(field(r, "gps"), "1.032 2 0.095");
  EXPECT_EQ(field(r, "speed"), "0.5");
  char expected[32];
  std::snprintf(expected, sizeof expected, "%.6f",
                abwb_test::fake_position(r.device("arm_1_joint_sensor"), 0.064));
  EXPECT_EQ(field(r, "position"), expected);
  EXPECT_EQ(field(r, "period"), "64");
  EXPECT_EQ(field(r, "key"), "-1");
  EXPECT_EQ(r.commands[0][r.device("compass")].sampling_period_ms, 32);
}

TEST(WebotsControllerC, LidarRangeImageOrderAndPointCloud) {
  const FakeRun r = run("lidar");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(field(r, "before"), "1");
  EXPECT_EQ(field(r, "width"), "667 layers 1 points 667");
  EXPECT_EQ(field(r, "fov"), "4.18879 range 0.02 5.6");
  EXPECT_EQ(field(r, "ranges"), "1.0000 1.1000 1");
  // Column j looks at fov/2 - (j + 0.5) fov/W: the first to the left (+y), the last right.
  const double fov = 4.18879, w = 667;
  const double first = fov / 2 - 0.5 * fov / w;
  char expected[96];
  std::snprintf(expected, sizeof expected, "%.5f %.5f %.5f 0", std::cos(first), std::sin(first),
                0.0);
  EXPECT_EQ(field(r, "first"), expected);
  std::snprintf(expected, sizeof expected, "%.5f %.5f", 1.333, 0.0);
  EXPECT_EQ(field(r, "middle"), expected);
  const double r_last = abwb_test::fake_range(0, 666);
  std::snprintf(expected, sizeof expected, "%.5f %.5f", r_last * std::cos(first),
                -r_last * std::sin(first));
  EXPECT_EQ(field(r, "last"), expected);
}

TEST(WebotsControllerC, CameraImageIsBgraAndRecognitionListsObjects) {
  const FakeRun r = run("camera");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(field(r, "before"), "1");
  EXPECT_EQ(field(r, "size"), "240 135 fov 2");
  const auto p = abwb_test::fake_bgra(3, 5);
  EXPECT_EQ(field(r, "rgb"), std::to_string(p[2]) + " " + std::to_string(p[1]) + " " +
                                 std::to_string(p[0]) + " gray " +
                                 std::to_string((p[0] + p[1] + p[2]) / 3));
  EXPECT_EQ(field(r, "recognition"), "1 1");
  EXPECT_EQ(field(r, "object"), "7 blue block 0.5 120");
}

TEST(WebotsControllerC, DisplayDrawingLandsInTheRegion) {
  const FakeRun r = run("display");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(field(r, "size"), "360 360");
  using Px = std::array<uint8_t, 4>;
  EXPECT_EQ(r.display_pixel(10, 20), (Px{255, 128, 128, 255}));  // red, then white at 0.5
  EXPECT_EQ(r.display_pixel(100, 100), (Px{0, 255, 0, 255}));
  EXPECT_EQ(r.display_pixel(102, 101), (Px{0, 255, 0, 255}));
  EXPECT_EQ(r.display_pixel(103, 100), (Px{0, 0, 0, 0}));
  EXPECT_EQ(r.display_pixel(100, 102), (Px{0, 0, 0, 0}));
  for (int x = 0; x <= 9; ++x) EXPECT_EQ(r.display_pixel(x, 50), (Px{0, 0, 255, 255}));
  EXPECT_EQ(r.display_pixel(10, 50), (Px{0, 0, 0, 0}));
  // "1" in blue at (200, 200): its top row is column 2 only, its second columns 1 and 2.
  EXPECT_EQ(r.display_pixel(202, 200), (Px{0, 0, 255, 255}));
  EXPECT_EQ(r.display_pixel(201, 200), (Px{0, 0, 0, 0}));
  EXPECT_EQ(r.display_pixel(201, 201), (Px{0, 0, 255, 255}));
  EXPECT_EQ(r.display_pixel(203, 206), (Px{0, 0, 255, 255}));  // the foot: columns 1..3
  EXPECT_EQ(r.display_pixel(204, 206), (Px{0, 0, 0, 0}));
}

TEST(WebotsControllerC, CustomDataBothWaysAndDevicesByIndex) {
  FakeOptions options;
  options.custom_data = "hello world";
  const FakeRun r = run("custom", options);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(field(r, "custom"), "hello world");
  EXPECT_EQ(field(r, "name"), "TIAGo Steel");
  EXPECT_EQ(field(r, "basic"), "32");
  EXPECT_EQ(r.custom_data, "pose 1.5 -2 0.25");
  // Devices by index: tag = index + 1, 0 past the end.
  EXPECT_EQ(field(r, "devices"), std::to_string(r.device_names.size()) + " head_1_joint 0");
  EXPECT_EQ(field(r, "lidar_type"), "1");
}

}  // namespace
