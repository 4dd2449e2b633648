// Shelf slot grid for randomised block layouts; see shelf_slots.hpp.
#include "sim/scenario/shelf_slots.hpp"

#include <cmath>

namespace ab {
namespace {

// Axis-aligned overlap of a cube (centre c, side a) with an item box, with clearance.
bool touches(const Vec3& c, double a, const Item& it) {
  for (int k = 0; k < 3; ++k) {
    const double reach = 0.5 * (a + it.size_m[k]) + kSlotItemClearance_m;
    if (std::abs(c[k] - it.center_m[k]) >= reach) return false;
  }
  return true;
}

}  // namespace

std::vector<Vec3> shelfSlots(const World& world, double block_size_m) {
  std::vector<Vec3> slots;
  for (const ShelfUnit& u : world.shelves) {
    const double c = std::cos(u.yaw_rad), s = std::sin(u.yaw_rad);
    const Vec2 ex{c, s}, ey{-s, c};  // the unit's own axes in the world
    const bool x_long = u.size_m[0] >= u.size_m[1];
    const Vec2 along = x_long ? ex : ey, across = x_long ? ey : ex;
    const double length = x_long ? u.size_m[0] : u.size_m[1];
    const double depth = x_long ? u.size_m[1] : u.size_m[0];
    // The front half is the side of the centre line that faces front_yaw_rad.
    const double facing =
        across[0] * std::cos(u.front_yaw_rad) + across[1] * std::sin(u.front_yaw_rad);
    const double depth_offset = (facing >= 0.0 ? 0.25 : -0.25) * depth;
    const double usable = length - 2.0 * kSlotEndMargin_m;
    if (length < block_size_m) continue;
    const int n =
        usable >= 0.0 ? static_cast<int>(std::floor(usable / kSlotPitch_m + 1e-9)) + 1 : 1;
    for (double board : u.board_heights_m) {
      for (int i = 0; i < n; ++i) {
        const double t = (i - 0.5 * (n - 1)) * kSlotPitch_m;
        const Vec3 p{u.center_m[0] + t * along[0] + depth_offset * across[0],
                     u.center_m[1] + t * along[1] + depth_offset * across[1],
                     board + 0.5 * block_size_m};
        bool free = true;
        for (const Item& it : world.items) free = free && !touches(p, block_size_m, it);
        if (free) slots.push_back(p);
      }
    }
  }
  return slots;
}

}  // namespace ab
