// The Webots controller library's C++ classes (webots::Robot, Motor, ...; libCppController) as a
// C++ controller uses them, against the test-only fake episode.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "tests/webots/webots_fake_episode.hpp"

namespace {

using abwb_test::FakeOptions;
using abwb_test::FakeRun;

std::string last(const FakeRun& r, const std::string& key) {
  std::istringstream lines(r.output);
  std::string line, value;
  while (std::getline(lines, line)) {
    if (line.rfind(key + " ", 0) == 0) value = line.substr(key.size() + 1);
  }
  return value;
}

TEST(WebotsControllerCpp, DrivesAndReadsThroughTheClasses) {
  FakeOptions options;
  options.steps = 4;
  const FakeRun r = abwb_test::run_fake_episode({AB_WEBOTS_CPP_CONTROLLER, "drive"}, options);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const int wheel = r.device("wheel_right_joint"), arm = r.device("arm_2_joint");
  ASSERT_EQ(r.commands.size(), 4u);
  EXPECT_EQ(r.commands[0][wheel].velocity, 2.5);
  EXPECT_TRUE(std::isinf(r.commands[0][wheel].target_position));
  EXPECT_EQ(r.commands[0][arm].target_position, 0.5);
  EXPECT_EQ(r.commands[0][arm].velocity, 1.95 / 2);
  EXPECT_EQ(last(r, "steps"), "3");
  char expected[32];
  std::snprintf(expected, sizeof expected, "%.4f",
                abwb_test::fake_position(r.device("wheel_right_joint_sensor"), 0.096));
  EXPECT_EQ(last(r, "encoder"), expected);  // the last sample before the end: 96 ms
  EXPECT_EQ(last(r, "sensor_motor"), "wheel_right_joint");
  EXPECT_EQ(last(r, "same"), "1");
  EXPECT_EQ(last(r, "range"), "1.0010");
  EXPECT_EQ(last(r, "gps"), "1.128");
  EXPECT_EQ(last(r, "key"), "-1");
}

TEST(WebotsControllerCpp, SecondRobotIsRefused) {
  const FakeRun r = abwb_test::run_fake_episode({AB_WEBOTS_CPP_CONTROLLER, "twice"}, {});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("only one Robot instance can be created per controller process"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("second created"), std::string::npos);
}

TEST(WebotsControllerCpp, SupervisorIsRefused) {
  const FakeRun r = abwb_test::run_fake_episode({AB_WEBOTS_CPP_CONTROLLER, "supervisor"}, {});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.fail_message,
            "the robot's software may not read the simulator's truth (Supervisor refused)");
}

}  // namespace
