// The places a block can stand for randomised block layouts: a grid of slots on every shelf
// board, along each shelf's length, in the front half of its depth.
#pragma once

#include <vector>

#include "sim/scenario/world.hpp"

namespace ab {

// Slots are spaced kSlotPitch_m apart along a shelf's long side, centred on the shelf, and keep
// at least kSlotEndMargin_m from its ends: a 15 m unit has 30 slots per board. Across the depth
// a slot sits at the middle of the front half (a quarter depth in front of the centre line),
// where the camera sees it and the arm reaches it. Height: z = board height + block size / 2.
constexpr double kSlotPitch_m = 0.5;
constexpr double kSlotEndMargin_m = 0.25;
constexpr double kSlotItemClearance_m = 0.01;  // a slot must keep this gap to every item

// Block centres of all free slots, in shelf, board, along-length order; slots whose block would
// touch a distractor item are left out.
std::vector<Vec3> shelfSlots(const World& world, double block_size_m);

}  // namespace ab
