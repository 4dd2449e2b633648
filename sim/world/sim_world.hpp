// The simulated robot in its store for one episode: Box2D rigid-body physics for the base and
// the static world, SUNDIALS (ARKODE or CVODE) for wheel motors and torso sway, and the sensors.
// It owns all mutable simulation state of the episode (MuJoCo's mjData); the Scenario is
// read-only.
#pragma once

#include <memory>

#include "robot/api/commands.hpp"
#include "robot/api/sensor_port.hpp"
#include "robot/geom/pose2.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// Ground truth that only the scorer and the trace may see.
struct TrueBaseState {
  Pose2 pose;
  double vx_m_s = 0.0;  // body-frame velocity of the axle centre
  double vy_m_s = 0.0;
  double yaw_rate_rad_s = 0.0;
  double wheel_left_rad_s = 0.0;  // wheel speeds (motor state)
  double wheel_right_rad_s = 0.0;
  double wheel_left_rad = 0.0;  // cumulative wheel angles (exact)
  double wheel_right_rad = 0.0;
  double sway_x_m = 0.0;  // torso displacement from rest, body frame
  double sway_y_m = 0.0;
  // Longitudinal wheel slip after the last step: contact-point velocity minus wheel surface
  // speed (m/s; 0 = pure rolling). Large when a wheel slides on its friction limit.
  double slip_left_m_s = 0.0;
  double slip_right_m_s = 0.0;
};

class SimWorld final : public SensorPort {
 public:
  SimWorld(const Scenario& scenario, const EpisodeSetup& setup);
  ~SimWorld() override;
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // Wheel speed set-points, held until the next call (the motors then follow with their lag).
  void command(const WheelCommand& cmd);
  // Advances one physics step of scenario.sim.physics_step_s.
  void step();

  TrueBaseState truth() const;
  // Number of times the base started touching a wall, shelf or table.
  int collisions() const;
  // Puts the robot at rest at `pose` (wheels stopped, torso at rest), e.g. between UMBmark runs.
  // Encoder counts continue from where they were, as on a real robot that is carried.
  void placeRobot(const Pose2& pose);

  // The torso lift from now on (m above its lowest; the scenario's arm.torso_m until the first
  // call): it raises the swaying mass and so the lever of its roll moment.
  void setTorsoLift(double lift_m);

  // The lidar's sweep rate from now on (at most its datasheet rate, robot.sensors.lidar.rate_hz).
  void setLidarRate(double rate_hz);
  void limitLidarRange(double range_m) override;

  // SensorPort
  double time_s() const override;
  EncoderReading encoders() override;
  CompassReading compass() override;
  const LidarScan* lidar() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
