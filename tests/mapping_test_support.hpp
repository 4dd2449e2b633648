// Test fixtures for the mapping tests: hand-made worlds and a brute-force lidar that marches
// along each ray over a true grid (slow but obviously right), independent of sim/world.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include "robot/api/readings.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/mapping/true_map.hpp"

namespace ab::test {

inline BoxObstacle box(double cx, double cy, double sx, double sy, double yaw = 0.0) {
  BoxObstacle b;
  b.center_m = {cx, cy};
  b.size_m = {sx, sy};
  b.yaw_rad = yaw;
  return b;
}

// A 10 x 8 m room (walls 0.2 m thick inside the floor) with three crates and a partition.
inline StorePlan roomWorld() {
  StorePlan w;
  w.floor_size_m = {10.0, 8.0};
  w.floor_center_m = {5.0, 4.0};
  w.walls = {box(0.1, 4.0, 0.2, 8.0), box(9.9, 4.0, 0.2, 8.0), box(5.0, 0.1, 10.0, 0.2),
             box(5.0, 7.9, 10.0, 0.2), box(5.0, 5.5, 0.2, 3.0)};
  w.tables = {box(2.5, 2.0, 1.0, 0.6, 0.4), box(7.5, 6.0, 0.8, 0.8), box(7.0, 2.5, 1.5, 0.5, -0.3)};
  return w;
}

// A sweep of `rays` beams over 240 degrees from `base` with the sensor at mount (0.2, 0): the
// range is the first point along the ray, in 5 mm steps, whose cell is an obstacle.
inline LidarScan marchScan(const BinaryGrid& truth, const Pose2& base, int rays = 121,
                           double range_max_m = 5.6) {
  LidarScan s;
  s.angle_min_rad = -2.0 * std::numbers::pi / 3.0;
  s.angle_increment_rad = (4.0 * std::numbers::pi / 3.0) / (rays - 1);
  s.range_min_m = 0.02;
  s.range_max_m = range_max_m;
  s.mount_x_m = 0.2;
  const Pose2 sensor = base.compose({s.mount_x_m, 0.0, 0.0});
  const GridGeometry& g = truth.geometry;
  for (int i = 0; i < rays; ++i) {
    const double a = sensor.yaw_rad + s.angle_min_rad + i * s.angle_increment_rad;
    const double c = std::cos(a), sn = std::sin(a);
    double r = std::numeric_limits<double>::infinity();
    for (double t = 0.0; t <= range_max_m; t += 0.005) {
      if (truth.blocked(g.cellX(sensor.x_m + t * c), g.cellY(sensor.y_m + t * sn))) {
        r = t;
        break;
      }
    }
    s.ranges_m.push_back(r);
  }
  return s;
}

}  // namespace ab::test
