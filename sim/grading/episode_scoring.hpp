// Turns what an episode recorded (true and believed trajectories of each run, counters) into
// the metric columns, with the pure functions of sim/score.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <utility>
#include <vector>

#include "robot/geom/pose2.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

struct RunTrajectories {
  std::vector<Eigen::Vector2d> route_world;  // commanded polyline, world frame
  std::vector<StampedPose2> truth;           // at control steps
  std::vector<StampedPose2> odometry_world;  // same instants, via the run's true start
  Pose2 odometry_end;                        // run's own odometry frame
  Pose2 truth_end;                           // true end seen from the run's true start
  // The program reported its odometry pose at every step from step `odometry_from` on (a
  // controller may start telling its pose a few steps in); else, or when it never did, drift,
  // ATE, RPE and UMBmark leave this run out. They are scored from that step on.
  bool odometry_reported = true;
  std::size_t odometry_from = kNeverReported;
  static constexpr std::size_t kNeverReported = static_cast<std::size_t>(-1);
  bool odometryScored() const { return odometry_reported && odometry_from < truth.size(); }
};

struct EpisodeScoreInput {
  std::vector<RunTrajectories> runs;
  double sim_time_s = 0.0;
  double distance_m = 0.0;
  int collisions = 0;
  int waypoints_reached = 0;
  double lidar_min_range_m = 0.0;
  bool square = false;  // UMBmark: runs alternate per direction, first half clockwise
  double square_side_m = 4.0;
  int runs_per_direction = 5;
  double nominal_track_m = 0.4044;
  const ScoreParams* score = nullptr;
};

struct EpisodeScores {
  std::vector<std::pair<std::string_view, double>> values;  // metric name → value
};

// Trajectory metrics of a multi-run episode are means over its runs (drift, heading, ATE) or
// pooled over all of them (RPE segments, cross-track samples).
EpisodeScores scoreEpisode(const EpisodeScoreInput& in);

}  // namespace ab
