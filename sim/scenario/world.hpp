// The true store as the simulator has it: the store plan plus target blocks and distractor items.
// World frame: x along the aisles, y across, z up; metres.
#pragma once

#include <string>
#include <vector>

#include "robot/api/store_plan.hpp"

namespace ab {

// A yellow target block: a cube, centre position.
struct Block {
  Vec3 center_m{};
  double size_m = 0.07;
};

// Anything else on a shelf (oranges, bottles, honey jars): drawn by the camera, never a target.
struct Item {
  std::string kind;
  Vec3 center_m{};
  Vec3 size_m{};
  Vec3 color_rgb{};  // 0..1
};

// The true store: its plan (what the robot is told) plus the blocks and items on the shelves.
struct World : StorePlan {
  std::vector<Block> blocks;
  std::vector<Item> items;
};

}  // namespace ab
