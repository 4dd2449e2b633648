// The store plan: what a robot is told about the store before it starts, as a floor plan would
// show it: floor, walls, shelf units with their board heights, tables. Never the blocks or the
// other items on the shelves (those are the simulator's truth, sim/scenario/world.hpp).
// World frame: x along the aisles, y across, z up; metres.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace ab {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

// A solid box standing on the floor, rotated by yaw_rad about z (walls, tables, crates).
struct BoxObstacle {
  std::string name;
  Vec2 center_m{};
  Vec2 size_m{};  // along the box's own x and y axes
  double yaw_rad = 0.0;
  double height_m = 1.0;
};

// A shelving unit: a box on the floor whose open front faces `front_yaw_rad` (world frame);
// items stand on boards whose top surfaces are at `board_heights_m`.
struct ShelfUnit {
  std::string name;
  Vec2 center_m{};
  Vec2 size_m{};  // along the unit's own x and y axes
  double yaw_rad = 0.0;
  double front_yaw_rad = 0.0;
  double height_m = 1.5;
  std::vector<double> board_heights_m;
};

struct StorePlan {
  Vec2 floor_size_m{30.0, 16.1};
  Vec2 floor_center_m{0.0, 0.0};
  std::vector<BoxObstacle> walls;
  std::vector<ShelfUnit> shelves;
  std::vector<BoxObstacle> tables;
};

}  // namespace ab
