// The pre-grasp pose: faces the block from the middle of the open side of its shelf.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/stack/pregrasp.hpp"

namespace ab {
namespace {

// A 4 m × 4 m grid at 0.05 m centred on the origin with a blocked band |y| < 0.5 (a shelf
// island inflated by the footprint), optionally closed on the -y side too (a shelf on a wall).
BinaryGrid band(bool close_minus_y) {
  BinaryGrid g;
  g.geometry = {-2.0, -2.0, 0.05, 80, 80};
  g.occupied.assign(g.geometry.cells(), 0);
  for (int iy = 0; iy < 80; ++iy)
    for (int ix = 0; ix < 80; ++ix) {
      const double y = g.geometry.centerY(iy);
      if (std::abs(y) < 0.5 || (close_minus_y && y < 0.0)) g.occupied[g.geometry.index(ix, iy)] = 1;
    }
  return g;
}

TEST(Pregrasp, FacesTheShelfFromItsOpenSide) {
  // Block near the +y face: at 0.75 m standoff only directions with 0.3 + 0.75 sin a > 0.5 are
  // free, an arc symmetric about +90 degrees, so the middle is straight across the aisle.
  const auto pose = choosePregraspPose(0.0, 0.3, band(true), {0.75, 72});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x_m, 0.0, 1e-12);
  EXPECT_NEAR(pose->y_m, 1.05, 1e-12);
  EXPECT_NEAR(pose->yaw_rad, -std::numbers::pi / 2, 1e-12);
}

TEST(Pregrasp, PrefersTheWiderOpening) {
  // Both faces open; the block sits at y = -0.2, nearer the -y face, so more of the circle
  // clears the band on that side: the base stands on the -y side facing +y.
  const auto pose = choosePregraspPose(0.0, -0.2, band(false), {0.75, 72});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x_m, 0.0, 1e-12);
  EXPECT_NEAR(pose->y_m, -0.95, 1e-12);
  EXPECT_NEAR(pose->yaw_rad, std::numbers::pi / 2, 1e-12);
}

TEST(Pregrasp, NoFreeDirectionGivesNothing) {
  BinaryGrid g = band(false);
  g.occupied.assign(g.geometry.cells(), 1);
  EXPECT_FALSE(choosePregraspPose(0.0, 0.0, g, {0.75, 72}).has_value());
}

}  // namespace
}  // namespace ab
