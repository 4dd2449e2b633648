// Recording replay frames; see replay_frames.hpp.
#include "core/batch/replay_frames.hpp"

#include "core/batch/episode_world.hpp"
#include "core/stack/robot_stack.hpp"

namespace ab {

void recordReplayFrame(ReplayRecording& rec, EpisodeWorld& world, RobotProgram& program) {
  const RobotStack* stack = program.builtinStack();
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
    f.belief = program.worldPose();
    f.lidar_m = rec.last_ranges_m;
    if (stack) f.grasp_state = graspStateName(stack->grasp().state());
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
    if (const OccupancyGrid* grid = stack ? stack->model().map() : nullptr) m.map = grid->cellMap();
    if (const BlockPerception* p = stack ? stack->perception() : nullptr)
      for (const MappedBlock& b : p->map().blocks())
        m.blocks_seen_m.emplace_back(b.position_m.x(), b.position_m.y());
    rec.maps.push_back(std::move(m));
  }
}

}  // namespace ab
