// The Webots API's units, frames, orderings and sentinels against the robot's own readings: a
// Python controller reads its devices through the episode's host (webots/host) while a
// scripted sensor port plays the robot, and what it printed is checked against what the port
// gave: the lidar's range image left to right (the port's last ray first), the compass's north
// vector in the robot's frame, the GPS in world metres at its own period, the wheel's encoder in
// radians accumulating, NaN before a sensor's first period, motor commands clamped at the limits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "webots/host/controller_runtime.hpp"
#include "webots/host/robot_devices.hpp"
#include "webots/host/webots_program.hpp"

namespace ab::webots {
namespace {

namespace fs = std::filesystem;

// A robot whose sensors read set values: time advances 32 ms per step; the wheel turns 0.1 rad
// per step; the heading is 0.3 rad; the lidar's ray i reads 1 + i / 1000 m.
class ScriptedPort final : public SensorPort {
 public:
  explicit ScriptedPort(const LidarGeometry& lidar) {
    scan_.angle_min_rad = -lidar.fov_rad / 2;
    scan_.angle_increment_rad = lidar.fov_rad / (lidar.rays - 1);
    for (int i = 0; i < lidar.rays; ++i) scan_.ranges_m.push_back(1.0 + i / 1000.0);
  }
  void advance() { t_s_ += 0.032; }
  double time_s() const override { return t_s_; }
  EncoderReading encoders() override { return {t_s_, 0.1 * std::round(t_s_ / 0.032), 0.0}; }
  CompassReading compass() override { return {t_s_, 0.3}; }
  const LidarScan* lidar() override { return &scan_; }
  GpsReading gps() override { return {t_s_, -5.0 + t_s_, 2.0, 0.0985, 1.0}; }
  ArmReading arm() override {
    ArmReading a;
    a.joints[1] = 0.5;
    return a;
  }

 private:
  double t_s_ = 0.0;
  LidarScan scan_;
};

TEST(WebotsHostConventions, ReadingsAndCommandsFollowWebots) {
  const fs::path logs = fs::temp_directory_path() / ("ab_conventions_" + std::to_string(getpid()));
  fs::create_directories(logs);
  RobotKnowledge knowledge;
  knowledge.robot.camera.enabled = false;
  ControllerLaunch launch;
  launch.file = std::string(AB_SOURCE_DIR) + "/tests/webots/controllers/report_readings.py";
  ScriptedPort port(knowledge.robot.lidar);
  CommandSink sink;
  RobotCommand last;
  std::optional<ArmCommand> arm;
  {
    WebotsProgram program(knowledge, tiagoDevices(knowledge), withRuntime(launch),
                          {60.0, logs.string(), "run"});
    program.begin(port, {});
    for (int k = 0; k < 6 && !program.finished(); ++k) {
      program.step(port, sink);
      last = sink.take();
      if (last.arm && !arm) arm = last.arm;
      port.advance();
    }
    EXPECT_EQ(program.failure(), "");
  }
  std::ifstream log(logs / "run.log");
  std::vector<nlohmann::json> lines;
  int warnings = 0;  // Webots' warnings for the commands past the limits
  for (std::string line; std::getline(log, line);) {
    if (line.rfind('{', 0) == 0)
      lines.push_back(nlohmann::json::parse(line));
    else
      warnings += line.find("Warning") != std::string::npos;
  }
  EXPECT_EQ(warnings, 2);
  fs::remove_all(logs);
  ASSERT_EQ(lines.size(), 4u);
  // Before the first step every sensor reads NaN (JSON null), as Webots documents.
  EXPECT_TRUE(lines[0]["wheel"].is_null());
  EXPECT_TRUE(lines[0]["compass"][0].is_null());
  EXPECT_TRUE(lines[0]["first"].is_null());
  for (int k = 1; k < 4; ++k) {
    const nlohmann::json& l = lines[k];
    SCOPED_TRACE(l.dump());
    const double t = l["t"];
    EXPECT_NEAR(t, 0.032 * k, 1e-9);
    // Left to right: the first value is the port's last (leftmost) ray, the last its first.
    EXPECT_NEAR(l["first"].get<double>(), 1.0 + (knowledge.robot.lidar.rays - 1) / 1000.0, 1e-6);
    EXPECT_NEAR(l["last"].get<double>(), 1.0, 1e-6);
    // North (+y of the world) seen from a robot heading 0.3 rad: (sin 0.3, cos 0.3, 0).
    EXPECT_NEAR(l["compass"][0].get<double>(), std::sin(0.3), 1e-12);
    EXPECT_NEAR(l["compass"][1].get<double>(), std::cos(0.3), 1e-12);
    EXPECT_NEAR(l["compass"][2].get<double>(), 0.0, 1e-12);
    // The wheel's encoder: radians, accumulating.
    EXPECT_NEAR(l["wheel"].get<double>(), 0.1 * k, 1e-12);
    EXPECT_NEAR(l["arm_1"].get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(l["max_velocity"].get<double>(), 10.1523, 1e-9);
    EXPECT_NEAR(l["max_position"].get<double>(), 2.68, 1e-9);
  }
  // The GPS, enabled at 64 ms: NaN until its first period, then world metres.
  EXPECT_TRUE(lines[1]["gps"][0].is_null());
  EXPECT_NEAR(lines[2]["gps"][0].get<double>(), -5.0 + 0.064, 1e-12);
  EXPECT_NEAR(lines[2]["gps"][1].get<double>(), 2.0, 1e-12);
  // The commands past the limits reached the robot clamped.
  EXPECT_NEAR(last.wheels.left_rad_s, 10.1523, 1e-9);
  ASSERT_TRUE(arm.has_value());
  EXPECT_NEAR(arm->joints[1], 2.68, 1e-12);
  ASSERT_TRUE(arm->joint_speed.has_value());         // Webots' motors: each joint on its own
  EXPECT_NEAR((*arm->joint_speed)[1], 1.95, 1e-12);  // the speed set defaults to the maximum
}

}  // namespace
}  // namespace ab::webots
