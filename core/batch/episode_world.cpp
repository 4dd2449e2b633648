// The episode's simulated robot: base, arm and camera behind one sensor port; see
// episode_world.hpp.
#include "core/batch/episode_world.hpp"

#include <algorithm>

namespace ab {

World episodeStore(const World& world, const EpisodeSetup& setup) {
  World w = world;
  w.blocks = setup.blocks;
  return w;
}

EpisodeWorld::EpisodeWorld(const Scenario& scenario, const EpisodeSetup& setup, const ArmModel& arm,
                           const ArmCommand& arm_start, CameraRenderer* renderer)
    : store_(episodeStore(scenario.world, setup)),
      base_(scenario, setup),
      arm_(arm, scenario.arm_physics, store_, toJointVector(arm_start.joints), arm_start.finger_m),
      renderer_(renderer),
      head_(headJoints(setup.robot.camera)),
      frame_interval_s_(1.0 / setup.robot.camera.rate_hz),
      camera_rng_(setup.seed, Stream::Camera) {
  arm_.command(arm_start, 0.0);
  if (setup.robot.camera.enabled && renderer_) {
    camera_.emplace(*renderer_, setup.robot.camera, setup.robot.noise_enabled);
    reloadSceneIfBlocksMoved();
  }
}

void EpisodeWorld::command(const RobotCommand& cmd) {
  base_.command(cmd.wheels);
  if (cmd.arm) arm_.command(*cmd.arm, base_.time_s());
  if (cmd.head) {
    // TIAGo's head joint limits (URDF head_1_joint, head_2_joint).
    head_.pan_rad = std::clamp(cmd.head->pan_rad, -1.24, 1.24);
    head_.tilt_rad = std::clamp(cmd.head->tilt_rad, -0.98, 0.79);
  }
}

void EpisodeWorld::step() {
  const double t0 = base_.time_s();
  base_.step();
  arm_.step(t0, base_.time_s() - t0, base_.truth().pose);
}

// The renderer draws the blocks still on their shelves: a block in the gripper or the basket
// is out of the shelf view, so the scene is rebuilt when a block leaves its shelf.
void EpisodeWorld::reloadSceneIfBlocksMoved() {
  std::vector<int> on_shelf;
  const std::vector<BlockFate>& fates = arm_.blockFates();
  for (std::size_t i = 0; i < fates.size(); ++i)
    if (fates[i] == BlockFate::OnShelf) on_shelf.push_back(static_cast<int>(i));
  if (scene_loaded_ && on_shelf == scene_blocks_) return;
  scene_loaded_ = true;
  std::vector<Block> blocks;
  for (int i : on_shelf) blocks.push_back(store_.blocks[static_cast<std::size_t>(i)]);
  renderer_->loadScene(store_, blocks);
  scene_blocks_ = std::move(on_shelf);
}

const CameraImage* EpisodeWorld::camera() {
  if (!camera_) return nullptr;
  const double t = base_.time_s();
  if (t + 1e-9 < next_frame_s_) return nullptr;
  next_frame_s_ = t + frame_interval_s_;
  reloadSceneIfBlocksMoved();
  frame_ = camera_->capture(base_.truth().pose, t, head_, camera_rng_, &frame_truth_);
  frame_.head_pan_rad = head_.pan_rad;
  frame_.head_tilt_rad = head_.tilt_rad;
  for (BlockView& v : frame_truth_) v.block = scene_blocks_[static_cast<std::size_t>(v.block)];
  return &frame_;
}

}  // namespace ab
