// A whole robot program in one file, brought from outside aislebench: the reference project's
// waypoint run (odometry from the wheel encoders, turn-then-drive to each waypoint, the preset
// grasp at the grab stops), registered as the RobotProgram "waypoint_run" and run over a batch
// of seeded episodes with the library, writing the same CSV as `aislebench run`.
//   waypoint_run SCENARIO OUT.csv [EPISODES]
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "batch/results/result_csv.hpp"
#include "batch/runner/batch_runner.hpp"
#include "robot/api/components.hpp"
#include "robot/arm/arm_model.hpp"
#include "robot/arm/grasp_machine.hpp"
#include "sim/scenario/load.hpp"
#include "robot/stack/robot_stack.hpp"  // armHoldCommand: the arm's basket preset while driving
#include "robot/stack/stack_settings.hpp"

namespace {

class WaypointRun final : public ab::RobotProgram {
 public:
  explicit WaypointRun(const ab::ProgramContext& c)
      : k_(c.knowledge),
        s_(c.params.settingsOrDefaults<ab::StackSettings>()),
        arm_(ab::tiagoSteelArm()),
        grasp_(arm_, s_.arm, ab::armHoldCommand(s_.arm), c.random.seed("ik")),
        drive_rad_s_(c.params.get("drive_speed_rad_s")),
        turn_rad_s_(c.params.get("turn_speed_rad_s")) {}

  void begin(ab::SensorPort& sensors, const ab::RunStart&) override {
    sensors.enable(ab::Sensor::Encoders, k_.control_step_s);  // all it reads: no lidar, no camera
    last_ = sensors.encoders();
    pose_ = {};
    next_ = 0;
    moves_ = 0;
    phase_ = Phase::Drive;
  }

  void step(ab::SensorPort& sensors, ab::CommandSink& out) override {
    const ab::EncoderReading now = sensors.encoders();
    const double moved_rad = std::abs(now.left_rad - last_.left_rad) +
                             std::abs(now.right_rad - last_.right_rad);
    integrate(now);
    if (!grasp_.idle()) {  // the base stands still while the arm works
      out.setWheels({});
      out.setArm(grasp_.step(now, sensors.arm()));
      return;
    }
    for (;;) {  // each pass handles the current waypoint; Next moves on within the same step
      if (next_ >= k_.mission.waypoints.size()) return out.setWheels({});
      const ab::Waypoint& w = k_.mission.waypoints[next_];
      const ab::ControlParams& c = s_.control;
      const double dx = w.x_m - pose_.x_m, dy = w.y_m - pose_.y_m;
      const double distance_m = std::hypot(dx, dy);
      const double bearing_error = ab::wrapAngle(std::atan2(dy, dx) - pose_.yaw_rad);
      switch (phase_) {
        case Phase::Drive:  // turn on the spot toward the point, then drive straight at it
          if (distance_m > c.goal_tolerance_m)
            return out.setWheels(towards(bearing_error, drive_rad_s_));
          if (w.action < 0 && !w.heading_rad) {
            phase_ = Phase::Next;  // a pass-through point
            continue;
          }
          phase_ = Phase::Settle;
          return out.setWheels({});
        case Phase::Settle: {  // at rest, decide the next fine move: heading, then position
          out.setWheels({});
          if (moved_rad > 1e-4) return;
          const double yaw = w.heading_rad.value_or(pose_.yaw_rad);
          const double along_m = dx * std::cos(yaw) + dy * std::sin(yaw);
          const bool turn = std::abs(ab::wrapAngle(yaw - pose_.yaw_rad)) > c.stop_heading_tolerance_rad;
          const bool creep = std::abs(along_m) > c.stop_position_tolerance_m;
          phase_ = ++moves_ > kMaxMoves || (!turn && !creep) ? Phase::Grasp
                   : turn                                   ? Phase::Turn
                                                            : Phase::Creep;
          return;
        }
        case Phase::Turn: {  // on the spot to the heading, proportionally, no slower than a floor
          const double error = ab::wrapAngle(w.heading_rad.value_or(pose_.yaw_rad) - pose_.yaw_rad);
          if (std::abs(error) > c.stop_heading_tolerance_rad) {
            double s = std::clamp(10.0 * c.stop_turn_gain * error, -turn_rad_s_, turn_rad_s_);
            if (std::abs(s) < c.stop_min_speed_rad_s) s = std::copysign(c.stop_min_speed_rad_s, error);
            return out.setWheels({-s, s});
          }
          phase_ = Phase::Settle;
          return out.setWheels({});
        }
        case Phase::Creep: {  // forwards or backwards along the heading onto the point, slowing
          const double yaw = w.heading_rad.value_or(pose_.yaw_rad);
          const double along_m = dx * std::cos(yaw) + dy * std::sin(yaw);
          if (std::abs(along_m) > c.stop_position_tolerance_m) {
            const double v = std::copysign(
                std::clamp(c.creep_gain * std::abs(along_m) / k_.robot.odometry.wheel_radius_m,
                           c.stop_min_speed_rad_s, c.creep_speed_rad_s),
                along_m);
            const double steer = 2.0 * ab::wrapAngle(yaw - pose_.yaw_rad);
            return out.setWheels({v - steer, v + steer});
          }
          phase_ = Phase::Settle;
          return out.setWheels({});
        }
        case Phase::Grasp:
          if (w.action >= 0) {
            grasp_.begin({w.action == 1 ? ab::ShelfLevel::High : ab::ShelfLevel::Low}, now.t_s);
            out.log(w.action == 1 ? "grasp high" : "grasp low");
          }
          phase_ = Phase::Next;
          return out.setWheels({});
        case Phase::Next:
          ++next_;
          moves_ = 0;
          driving_ = false;
          phase_ = Phase::Drive;
          continue;
      }
    }
  }

  bool finished() const override {
    return next_ >= k_.mission.waypoints.size() && grasp_.idle();
  }
  void report(ab::StepReport& out) const override {
    out.odometry_pose = pose_;
    out.world_pose = k_.start.compose(pose_);
    out.waypoints_reached = static_cast<int>(next_);
  }

 private:
  enum class Phase { Drive, Settle, Turn, Creep, Grasp, Next };
  static constexpr int kMaxMoves = 6;  // fine moves at one stop before it grasps where it is

  // Turn-then-drive toward a bearing error at `speed_rad_s` of wheel speed.
  ab::WheelCommand towards(double bearing_error_rad, double speed_rad_s) {
    const ab::ControlParams& c = s_.control;
    if (std::abs(bearing_error_rad) < c.bearing_tolerance_rad) driving_ = true;
    if (std::abs(bearing_error_rad) > c.bearing_retry_rad) driving_ = false;
    if (driving_ && c.velocity_matching) {  // the reference fix: the faster wheel waits
      ab::WheelCommand cmd{speed_rad_s, speed_rad_s};
      if (std::abs(speed_l_ - speed_r_) > c.matching_tolerance_rad_s)
        (speed_l_ > speed_r_ ? cmd.left_rad_s : cmd.right_rad_s) = std::min(
            speed_rad_s, std::max(0.0, std::min(speed_l_, speed_r_)) + c.matching_offset_rad_s);
      return cmd;
    }
    if (driving_) return {speed_rad_s, speed_rad_s};
    const double turn = std::copysign(std::min(turn_rad_s_, speed_rad_s), bearing_error_rad);
    return {-turn, turn};
  }

  // Differential-drive dead reckoning from the encoders with the believed wheel radius and track.
  void integrate(const ab::EncoderReading& now) {
    const ab::OdometryParams& o = k_.robot.odometry;
    const double left_m = (now.left_rad - last_.left_rad) * o.wheel_radius_m;
    const double right_m = (now.right_rad - last_.right_rad) * o.wheel_radius_m;
    const double turn_rad = (right_m - left_m) / o.track_m;
    const double mid_rad = pose_.yaw_rad + 0.5 * turn_rad;
    pose_.x_m += 0.5 * (left_m + right_m) * std::cos(mid_rad);
    pose_.y_m += 0.5 * (left_m + right_m) * std::sin(mid_rad);
    pose_.yaw_rad = ab::wrapAngle(pose_.yaw_rad + turn_rad);
    if (now.t_s > last_.t_s) {  // the measured wheel speeds
      speed_l_ = (now.left_rad - last_.left_rad) / (now.t_s - last_.t_s);
      speed_r_ = (now.right_rad - last_.right_rad) / (now.t_s - last_.t_s);
    }
    last_ = now;
  }

  const ab::RobotKnowledge& k_;
  // The scenario's control and arm sections, which the episode gives every program as settings
  // (the built-in stack's tuning; kept alive with the program's parameters).
  const ab::StackSettings& s_;
  ab::ArmModel arm_;
  ab::GraspMachine grasp_;
  double drive_rad_s_, turn_rad_s_;
  ab::EncoderReading last_;
  ab::Pose2 pose_;
  double speed_l_ = 0.0, speed_r_ = 0.0;  // rad/s
  std::size_t next_ = 0;
  Phase phase_ = Phase::Drive;
  int moves_ = 0;
  bool driving_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: waypoint_run SCENARIO OUT.csv [EPISODES]\n";
    return 2;
  }
  ab::Components components = ab::componentsWithBuiltins();
  components.programs.add(
      {"waypoint_run",
       "the reference project's waypoint run, in one file",
       {{"drive_speed_rad_s", "rad/s", 5.0, 0.1, 10.0, "wheel speed when driving straight"},
        {"turn_speed_rad_s", "rad/s", 2.0, 0.1, 10.0, "wheel speed when turning on the spot"}},
       [](const ab::ProgramContext& c) { return std::make_unique<WaypointRun>(c); }});
  ab::LoadOptions options;
  options.components = &components;
  options.overrides = {ab::parseOverride("program.name=waypoint_run")};
  if (argc > 3) options.episodes = std::stoi(argv[3]);
  try {
    const ab::ScenarioSet set = ab::loadScenario(argv[1], options);
    const ab::BatchResult result = ab::runBatch(set, ab::runEpisode, {});
    std::ofstream(argv[2]) << ab::resultCsv(set, result.rows);
    std::cout << result.rows.size() << " episodes written to " << argv[2] << "\n";
    return result.anyError() ? 3 : 0;
  } catch (const ab::InputError& e) {
    std::cerr << "waypoint_run: " << e.what() << "\n";
    return 2;
  }
}
