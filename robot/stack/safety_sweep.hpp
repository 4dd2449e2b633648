// The geometry of the lidar safety layer: how far the base's round footprint can travel along
// a motion before it touches a lidar return, and a short memory of the returns seen near the
// base (the sweep covers 240 degrees; the sector behind the base is blind, but what lies there
// was seen on the way in). The footprint is a disc centred on the wheel axle, so turning on the
// spot sweeps nothing: only the base's travel along its heading, straight or on an arc, can
// bring a return into it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "robot/api/readings.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

struct Point2d {
  double x_m = 0.0;
  double y_m = 0.0;
};

// The arc length the centre of a disc of radius_m, starting at the base origin with heading +x,
// can travel before the disc touches `p` (base frame): forward (direction > 0) or backward,
// on the arc of curvature curvature_1_m = yaw rate / signed forward speed, as a pair of wheel
// speeds gives it (0 = straight; driving forward, positive turns left). A point the
// disc already overlaps blocks the motion at once (0) when the motion brings the centre nearer
// to it and is passed otherwise. +infinity when the disc never touches it.
double freeTravel_m(const Point2d& p, double radius_m, double direction, double curvature_1_m);

// The least freeTravel_m over `points`.
double freeTravel_m(const std::vector<Point2d>& points, double radius_m, double direction,
                    double curvature_1_m);

// Lidar returns kept in the odometry frame for memory_s after the sweep that saw them, within
// keep_range_m of the base then; one per grid cell of cell_m (the newest sweep's wins).
class ReturnMemory {
 public:
  ReturnMemory(double memory_s, double keep_range_m, double cell_m = 0.02);
  // Adds the returns of `scan` (whose bearing from the base lies within ±half_angle_rad), seen
  // from `odom_pose`, and forgets the returns older than memory_s or out of range.
  void add(const LidarScan& scan, const Pose2& odom_pose, double half_angle_rad);
  // The kept returns in the frame of the base at `odom_pose`.
  void inBaseFrame(const Pose2& odom_pose, std::vector<Point2d>* out) const;
  std::size_t size() const { return points_.size(); }

 private:
  struct Kept {
    double x_m, y_m, t_s;
    std::int64_t cell;
  };
  std::int64_t cellOf(double x_m, double y_m) const;
  // The cosine and sine of each ray's angle in the sensor frame: every sweep of a lidar has
  // the same fan, so they are computed once per fan geometry, not once per return.
  void cacheFan(const LidarScan& scan);
  double memory_s_, keep_range_m_, cell_m_;
  std::vector<Kept> points_;  // sorted by cell, one per cell
  // Scratch reused from sweep to sweep (no allocation per sweep).
  std::vector<Kept> fresh_;                          // this sweep's returns in sweep order
  std::vector<Kept> next_;                           // the merged memory before points_ takes it
  std::vector<std::pair<std::int64_t, int>> order_;  // (cell, index into fresh_)
  double fan_angle_min_rad_ = 0.0, fan_increment_rad_ = 0.0;
  std::vector<double> fan_cos_, fan_sin_;
};

}  // namespace ab
