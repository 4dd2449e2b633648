// Recording replay frames; see replay_frames.hpp.
#include "sim/episode/replay_frames.hpp"

#include <limits>

#include "robot/api/robot_program.hpp"
#include "sim/episode/episode_world.hpp"

namespace ab {

void recordReplayFrame(ReplayRecording& rec, EpisodeWorld& world, const StepReport& step,
                       const RobotProgram& program) {
  if (const LidarScan* scan = world.lastLidar()) {
    if (rec.lidar_angle_step_rad == 0.0) {
      rec.lidar_angle_min_rad = scan->angle_min_rad;
      rec.lidar_angle_step_rad = scan->angle_increment_rad * ReplayRecording::kLidarStride;
      rec.lidar_mount_x_m = scan->mount_x_m;
      rec.lidar_mount_y_m = scan->mount_y_m;
    }
    rec.last_ranges_m.clear();
    for (std::size_t i = 0; i < scan->ranges_m.size(); i += ReplayRecording::kLidarStride)
      rec.last_ranges_m.push_back(static_cast<float>(scan->ranges_m[i]));
  }
  if (const CameraImage* image = rec.keep_camera ? world.lastCameraFrame() : nullptr)
    if (rec.camera_frames.empty() || rec.camera_frames.back().t_s != image->t_s)
      rec.camera_frames.push_back(*image);
  const double t = world.time_s();
  if (t + 1e-9 >= rec.next_frame_s) {
    rec.next_frame_s = t + rec.frame_period_s;
    ReplayFrame f;
    f.t_s = t;
    f.truth = world.base().truth().pose;
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    f.belief = step.world_pose.value_or(Pose2{kNaN, kNaN, kNaN});
    f.lidar_m = rec.last_ranges_m;
    f.grasp_state = step.activity;
    const JointVector& q = world.armTruth().joints();
    f.arm_joints.assign(q.data(), q.data() + q.size());
    f.held_block = world.armTruth().heldBlock();
    f.blocks_in_basket = world.armTruth().blocksInBasket();
    f.base_collisions = world.base().collisions();
    f.camera_frame = static_cast<int>(rec.camera_frames.size()) - 1;
    rec.frames.push_back(std::move(f));
  }
  if (t + 1e-9 >= rec.next_map_s) {
    rec.next_map_s = t + rec.map_period_s;
    MapSnapshot m;
    m.t_s = t;
    BeliefReport beliefs;
    beliefs.snapshot = true;
    program.reportBeliefs(beliefs);
    if (beliefs.map) m.map = std::move(*beliefs.map);
    if (beliefs.blocks)
      for (const BlockBelief& b : *beliefs.blocks)
        m.blocks_seen_m.emplace_back(b.position_m.x(), b.position_m.y());
    rec.maps.push_back(std::move(m));
  }
}

}  // namespace ab
