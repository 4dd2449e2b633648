// The robot program "webots": the user's Webots controller, run unchanged as a process of its
// own per episode and stepped in lockstep with the episode over the channel. Its devices read
// what the robot's sensors give (SensorPort) and its motors drive the robot's joints and
// wheels (CommandSink); like any program it sees no truth.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/api/robot_program.hpp"
#include "webots/host/channel_region.hpp"
#include "webots/host/controller_process.hpp"
#include "webots/host/robot_devices.hpp"

namespace ab::webots {

struct WebotsRunOptions {
  double step_wall_limit_s = 60.0;  // wall time the controller may take between two steps
  std::string log_dir;              // --keep-logs: where its output and display go ("": none)
  std::string log_name;             // the episode's file stem there, e.g. "c0_e3"
};

class WebotsProgram final : public RobotProgram {
 public:
  WebotsProgram(const RobotKnowledge& knowledge, RobotDevices devices, ControllerLaunch launch,
                WebotsRunOptions options);
  ~WebotsProgram() override;

  void begin(SensorPort& sensors, const RunStart& run) override;
  void step(SensorPort& sensors, CommandSink& commands) override;
  bool finished() const override { return ended_; }
  // Its pose belief when the controller reports one (customData "pose X Y YAW").
  void report(StepReport& out) const override;
  // Why the controller ended badly ("" when it did not): the row's message, scored as far as
  // it got.
  std::string failure() const override { return failure_; }

 private:
  struct DeviceState {
    double next_due_s = 0.0;   // a sensor's next sample
    int period_ms = 0;         // as last seen in the channel
    int recognition_ms = 0;    // a camera's recognition period, as last seen
    double sent_target = 0.0;  // a motor's last target handed on
  };

  bool awaitRequest();
  void readCommands(SensorPort& sensors, double t_s);
  void sample(SensorPort& sensors, double t_s);
  void drive(SensorPort& sensors, CommandSink& commands);
  void writeRecognized(const std::vector<RecognizedObject>* seen, std::uint8_t* at,
                       abwb_reading& reading);
  void end(const std::string& failure);
  void keepLogs();
  std::string controllerName() const;
  void parseCustomData();

  const RobotKnowledge& knowledge_;
  RobotDevices devices_;
  ControllerLaunch launch_;
  WebotsRunOptions options_;
  ChannelRegion region_;
  std::optional<ControllerProcess> process_;
  std::vector<DeviceState> state_;
  double basic_step_s_;
  int steps_left_ = 0;
  bool started_ = false;
  bool ended_ = false;
  std::string failure_;
  std::optional<Pose2> reported_;  // the controller's own pose belief (customData "pose x y yaw")
  std::optional<HeadCommand> head_sent_;
  std::optional<ArmCommand> arm_sent_;
  double head_pan_rad_ = 0.0;  // the head as commanded (it reaches a target within a frame)
  double head_tilt_rad_ = 0.0;
};

}  // namespace ab::webots
