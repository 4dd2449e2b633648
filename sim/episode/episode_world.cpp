// The episode's simulated robot: base, arm and camera behind one sensor port; see
// episode_world.hpp.
#include "sim/episode/episode_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "robot/camera/head_kinematics.hpp"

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
      camera_min_interval_s_(1.0 / setup.robot.camera.rate_hz),
      frame_interval_s_(camera_min_interval_s_),
      camera_rng_(setup.seed, Stream::Camera),
      control_step_s_(scenario.sim.control_step_s),
      lidar_max_rate_hz_(setup.robot.lidar.enabled ? setup.robot.lidar.rate_hz : 0.0) {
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
  base_.setTorsoLift(arm_.joints()[0]);  // joint 0 is the torso lift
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

void EpisodeWorld::enable(Sensor sensor, double period_s) {
  if (!(period_s >= 0.0) || !std::isfinite(period_s))
    throw std::invalid_argument("a sensor's sampling period must be a finite number >= 0 s");
  Sampling& s = sampling_[static_cast<std::size_t>(sensor)];
  const double t = base_.time_s();
  if (period_s > 0.0 && sensor == Sensor::Lidar) {
    if (lidar_max_rate_hz_ <= 0.0) throw std::logic_error("this robot has no lidar");
    // No faster than a sweep takes; the datasheet's own period keeps its exact grid.
    const double rate_hz =
        period_s <= 1.0 / lidar_max_rate_hz_ ? lidar_max_rate_hz_ : 1.0 / period_s;
    base_.setLidarRate(rate_hz);
    period_s = 1.0 / rate_hz;
  }
  if (period_s > 0.0 && sensor == Sensor::Camera) {
    if (!camera_) throw std::logic_error("this robot has no head camera");
    period_s = std::max(period_s, camera_min_interval_s_);
  }
  if (s.period_s == 0.0) s.next_s = t;  // an enabled sensor samples at once
  s.period_s = period_s;
  if (sensor == Sensor::Camera && period_s > 0.0) {
    if (frame_interval_s_ != period_s) next_frame_s_ = std::min(next_frame_s_, t + period_s);
    frame_interval_s_ = period_s;
  }
}

bool EpisodeWorld::sampleDue(Sensor sensor, const char* what) {
  Sampling& s = sampling_[static_cast<std::size_t>(sensor)];
  if (s.period_s == 0.0)
    throw std::logic_error(std::string(what) + " read while disabled: enable it first");
  const double t = base_.time_s();
  if (s.period_s <= control_step_s_) return true;  // every control step reads a new sample
  if (t + 1e-9 < s.next_s) return false;
  s.next_s = t + s.period_s;
  return true;
}

EncoderReading EpisodeWorld::encoders() {
  if (sampleDue(Sensor::Encoders, "the wheel encoders were")) encoders_ = base_.encoders();
  return encoders_;
}

CompassReading EpisodeWorld::compass() {
  if (sampleDue(Sensor::Compass, "the compass was")) compass_ = base_.compass();
  return compass_;
}

GpsReading EpisodeWorld::gps() {
  if (sampleDue(Sensor::Gps, "the GPS was")) {
    // The receiver sits on the base (the reference world's lidar slot), at the axle's height.
    constexpr double kGpsHeight_m = 0.0985;
    const TrueBaseState truth = base_.truth();
    gps_ = {base_.time_s(), truth.pose.x_m, truth.pose.y_m, kGpsHeight_m,
            std::hypot(truth.vx_m_s, truth.vy_m_s)};
  }
  return gps_;
}

const LidarScan* EpisodeWorld::lidar() {
  if (sampling_[static_cast<std::size_t>(Sensor::Lidar)].period_s == 0.0)
    return last_scan_ = nullptr;  // disabled: no sweep is computed
  last_scan_ = base_.lidar();
  if (last_scan_)
    for (const double r : last_scan_->ranges_m)
      lidar_min_range_m_ = std::min(lidar_min_range_m_, r);
  return last_scan_;
}

const CameraImage* EpisodeWorld::camera() {
  if (!camera_ || sampling_[static_cast<std::size_t>(Sensor::Camera)].period_s == 0.0)
    return nullptr;  // disabled: nothing is rendered
  const double t = base_.time_s();
  if (t + 1e-9 < next_frame_s_) return nullptr;
  next_frame_s_ = t + frame_interval_s_;
  reloadSceneIfBlocksMoved();
  camera_->capture(base_.truth().pose, t, head_, camera_rng_, frame_, &frame_truth_);
  frame_.head_pan_rad = head_.pan_rad;
  frame_.head_tilt_rad = head_.tilt_rad;
  for (BlockView& v : frame_truth_) v.block = scene_blocks_[static_cast<std::size_t>(v.block)];
  recognized_fresh_ = false;
  return &frame_;
}

const std::vector<RecognizedObject>* EpisodeWorld::recognition() {
  if (!camera_ || frame_.rgb.empty()) return nullptr;
  if (recognized_fresh_) return &recognized_;
  recognized_fresh_ = true;
  recognized_.clear();
  // The optical frame (x right, y down, z ahead) turned into Webots' camera frame.
  const Eigen::Isometry3d world_to_camera = cameraInWorld(base_.truth().pose, head_).inverse();
  for (const BlockView& v : frame_truth_) {
    const Block& b = store_.blocks[static_cast<std::size_t>(v.block)];
    const Eigen::Vector3d c =
        world_to_camera * Eigen::Vector3d(b.center_m[0], b.center_m[1], b.center_m[2]);
    RecognizedObject o;
    o.id = v.block + 1;
    o.position_m[0] = c.z();
    o.position_m[1] = -c.x();
    o.position_m[2] = -c.y();
    o.size_m[0] = o.size_m[1] = b.size_m;
    o.u_px = v.u_px;
    o.v_px = v.v_px;
    // The visible pixels as a square: what a bounding box of the block's face spans.
    const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(v.pixels))));
    o.width_px = o.height_px = side;
    o.color[0] = 1.0;  // the targets' colour
    o.color[1] = 1.0;
    o.color[2] = 0.0;
    o.model = "target block";
    recognized_.push_back(o);
  }
  return &recognized_;
}

}  // namespace ab
