// What an episode replay shows beyond the trajectories of the trace: at a fixed simulated-time
// period, the lidar sweep, the arm and grasp state and the blocks in the basket, and at a
// longer period a snapshot of the robot's map and of the blocks its camera has mapped. Recorded
// only when the trace is kept (report, replay, render, run --trace); the head-camera frames the
// robot saw only when asked (replay --camera-inset).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "robot/api/camera_image.hpp"
#include "robot/api/readings.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/mapping/cell_map.hpp"

namespace ab {

class EpisodeWorld;
class RobotProgram;
struct StepReport;

struct ReplayFrame {
  double t_s = 0.0;
  Pose2 truth, belief;  // world frame; belief = the program's world pose
  // The newest lidar sweep's ranges (every kLidarStride-th ray; +inf = nothing in range).
  std::vector<float> lidar_m;
  std::string grasp_state;  // the program's reported activity (the built-in stack: its grasp state)
  std::vector<double> arm_joints;  // true joints: [0] torso (m), [1..7] arm (rad)
  int held_block = -1;
  int blocks_in_basket = 0;
  int base_collisions = 0;  // contacts begun so far
  int camera_frame = -1;    // the newest ReplayRecording::camera_frames entry by then, if kept
};

struct MapSnapshot {
  double t_s = 0.0;
  CellMap map;                                 // empty cells when mapping is off
  std::vector<Eigen::Vector2d> blocks_seen_m;  // the camera's block map (world frame)
};

struct ReplayRecording {
  // Every 8th ray and a map every 4 s keep a 4-minute episode's replay under 1 MB of JSON.
  static constexpr int kLidarStride = 8;
  double frame_period_s = 0.2;
  double map_period_s = 4.0;
  // Lidar geometry of the sweeps (the first one seen).
  double lidar_angle_min_rad = 0.0, lidar_angle_step_rad = 0.0;
  double lidar_mount_x_m = 0.0, lidar_mount_y_m = 0.0;
  std::vector<ReplayFrame> frames;
  std::vector<MapSnapshot> maps;
  // The head-camera frames the robot saw, each once (only when keep_camera is set: a 240 x 135
  // frame at 2 Hz is ~200 KB per simulated second).
  bool keep_camera = false;
  std::vector<CameraImage> camera_frames;

  // Recording state.
  double next_frame_s = 0.0, next_map_s = 0.0;
  std::vector<float> last_ranges_m;
};

// Called once per control step after the program's step: records a frame and a map snapshot
// when their periods have passed. Reads the world's truth (arm, basket) and what the program
// reports: `step` (its pose, its activity) and, at a snapshot, its map and mapped blocks.
void recordReplayFrame(ReplayRecording& rec, EpisodeWorld& world, const StepReport& step,
                       const RobotProgram& program);

}  // namespace ab
