// The simulated robot of one episode as its software sees it: the base in its store (SimWorld),
// the arm and gripper (ArmSim) and the head camera (HeadCamera), behind one SensorPort. Owns the
// episode's copy of the world with its (maybe re-laid) blocks; ground truth is for scoring only.
#pragma once

#include <optional>
#include <vector>

#include "core/arm/arm_model.hpp"
#include "core/sim/arm_sim.hpp"
#include "core/camera/head_camera.hpp"
#include "core/io/commands.hpp"
#include "core/io/sensor_port.hpp"
#include "core/rng/rng.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/sim_world.hpp"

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
  double time_s() const override { return base_.time_s(); }
  EncoderReading encoders() override { return base_.encoders(); }
  CompassReading compass() override { return base_.compass(); }
  const LidarScan* lidar() override { return last_scan_ = base_.lidar(); }
  // What the last lidar() call returned (nullptr: no new sweep then); valid until the next call.
  const LidarScan* lastLidar() const { return last_scan_; }
  const CameraImage* camera() override;
  ArmReading arm() override { return arm_.reading(); }

 private:
  void reloadSceneIfBlocksMoved();

  World store_;
  SimWorld base_;
  ArmSim arm_;
  CameraRenderer* renderer_;
  std::optional<HeadCamera> camera_;
  HeadJoints head_;
  double frame_interval_s_;
  Rng camera_rng_;
  double next_frame_s_ = 0.0;
  CameraImage frame_;
  std::vector<BlockView> frame_truth_;
  bool scene_loaded_ = false;
  std::vector<int> scene_blocks_;  // store block index of each block loaded into the renderer
  const LidarScan* last_scan_ = nullptr;
};

}  // namespace ab
