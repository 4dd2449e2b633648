// The robot program's view of the simulated robot: a SensorPort that forwards every reading to
// the episode's world and has nothing else, so the program's port is not the world itself (a
// dynamic_cast of it finds no EpisodeWorld, and no ground truth is reachable through its type).
#pragma once

#include "robot/api/sensor_port.hpp"
#include "sim/episode/episode_world.hpp"

namespace ab {

class ProgramPort final : public SensorPort {
 public:
  explicit ProgramPort(EpisodeWorld& world) : world_(world) {}

  void enable(Sensor sensor, double period_s) override { world_.enable(sensor, period_s); }
  void limitLidarRange(double range_m) override { world_.limitLidarRange(range_m); }
  double time_s() const override { return world_.time_s(); }
  EncoderReading encoders() override { return world_.encoders(); }
  CompassReading compass() override { return world_.compass(); }
  const LidarScan* lidar() override { return world_.lidar(); }
  const CameraImage* camera() override { return world_.camera(); }
  ArmReading arm() override { return world_.arm(); }
  GpsReading gps() override { return world_.gps(); }
  const std::vector<RecognizedObject>* recognition() override { return world_.recognition(); }

 private:
  EpisodeWorld& world_;
};

}  // namespace ab
