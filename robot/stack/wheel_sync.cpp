// Wheel synchronisation: the share both wheels can follow; see wheel_sync.hpp.
#include "robot/stack/wheel_sync.hpp"

#include <algorithm>
#include <cmath>

namespace ab {

double wheelSyncShare(const WheelSpeeds& wanted, const WheelSpeeds& measured, double lead_rad_s) {
  double share = 1.0;
  const double want[2] = {wanted.left_rad_s, wanted.right_rad_s};
  const double made[2] = {measured.left_rad_s, measured.right_rad_s};
  for (int w = 0; w < 2; ++w) {
    const double magnitude = std::abs(want[w]);
    if (magnitude <= lead_rad_s) continue;
    const double progress = std::max(0.0, want[w] > 0.0 ? made[w] : -made[w]);
    share = std::min(share, (progress + lead_rad_s) / magnitude);
  }
  return share;
}

}  // namespace ab
