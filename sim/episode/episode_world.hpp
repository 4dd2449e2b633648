// The simulated robot of one episode as its software sees it: the base in its store (SimWorld),
// the arm and gripper (ArmSim) and the head camera (HeadCamera), behind one SensorPort whose
// sensors sample at the periods the program enables them with (all off until then). Owns the
// episode's copy of the world with its (maybe re-laid) blocks; ground truth is for scoring only.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "robot/api/commands.hpp"
#include "robot/api/sensor_port.hpp"
#include "robot/arm/arm_model.hpp"
#include "robot/rng/rng.hpp"
#include "sim/camera/head_camera.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/arm_sim.hpp"
#include "sim/world/sim_world.hpp"

namespace ab {

// The store with this episode's blocks in place of the scenario's.
World episodeStore(const World& world, const EpisodeSetup& setup);

class EpisodeWorld final : public SensorPort {
 public:
  // `renderer`: this worker's camera renderer, or nullptr when the camera is off. The arm starts
  // at `arm_start` with the gripper open.
  EpisodeWorld(const Scenario& scenario, const EpisodeSetup& setup, const ArmModel& arm,
               const ArmCommand& arm_start, CameraRenderer* renderer);

  void command(const RobotCommand& cmd);
  // One physics step of the base, then the arm over the same interval at the base's new pose.
  void step();

  SimWorld& base() { return base_; }
  const ArmSim& armTruth() const { return arm_; }
  const World& store() const { return store_; }
  // Ground truth of the newest frame camera() returned: the blocks visible in its noise-free
  // render (indices into store().blocks).
  const std::vector<BlockView>& frameTruth() const { return frame_truth_; }

  // SensorPort
  void enable(Sensor sensor, double period_s) override;
  double time_s() const override { return base_.time_s(); }
  EncoderReading encoders() override;
  CompassReading compass() override;
  const LidarScan* lidar() override;
  void limitLidarRange(double range_m) override { base_.limitLidarRange(range_m); }
  // What the last lidar() call returned (nullptr: no new sweep then); valid until the next call.
  const LidarScan* lastLidar() const { return last_scan_; }
  // The shortest range of every sweep the robot read (+inf before the first).
  double lidarMinRange_m() const { return lidar_min_range_m_; }
  const CameraImage* camera() override;
  const std::vector<RecognizedObject>* recognition() override;
  // The newest frame captured for the program (nullptr before the first), for replays.
  const CameraImage* lastCameraFrame() const { return frame_.rgb.empty() ? nullptr : &frame_; }
  ArmReading arm() override { return arm_.reading(); }
  GpsReading gps() override;

 private:
  void reloadSceneIfBlocksMoved();
  // Whether an enabled encoder or compass takes a new sample now (else its last one is read);
  // reading it while disabled is the program's error.
  bool sampleDue(Sensor sensor, const char* what);

  World store_;
  SimWorld base_;
  ArmSim arm_;
  CameraRenderer* renderer_;
  std::optional<HeadCamera> camera_;
  HeadJoints head_;
  double camera_min_interval_s_;  // at the camera's frame rate
  double frame_interval_s_;
  Rng camera_rng_;
  double next_frame_s_ = 0.0;
  CameraImage frame_;
  std::vector<BlockView> frame_truth_;
  std::vector<RecognizedObject> recognized_;  // frame_truth_ as the recognition reports it
  bool recognized_fresh_ = false;
  bool scene_loaded_ = false;
  std::vector<int> scene_blocks_;  // store block index of each block loaded into the renderer
  const LidarScan* last_scan_ = nullptr;
  double lidar_min_range_m_ = std::numeric_limits<double>::infinity();
  // Each sensor's period (0 = disabled) and when its next sample is due.
  struct Sampling {
    double period_s = 0.0;
    double next_s = 0.0;
  };
  std::array<Sampling, 5> sampling_{};
  double control_step_s_;
  double lidar_max_rate_hz_;  // 0: the robot has no lidar
  EncoderReading encoders_;
  CompassReading compass_;
  GpsReading gps_;
};

}  // namespace ab
