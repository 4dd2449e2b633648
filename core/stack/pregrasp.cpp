// The pre-grasp pose: widest free arc of approach directions; see pregrasp.hpp.
#include "core/stack/pregrasp.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace ab {

std::optional<Pose2> choosePregraspPose(double block_x_m, double block_y_m,
                                        const BinaryGrid& cspace, const PregraspParams& params) {
  const int n = params.directions;
  if (n < 1) return std::nullopt;
  const double step = 2.0 * std::numbers::pi / n;
  // Direction k points from the block to the base.
  const GridGeometry& g = cspace.geometry;
  auto base_at = [&](int k) {
    const double a = (k % n) * step;
    return Pose2{block_x_m + params.standoff_m * std::cos(a),
                 block_y_m + params.standoff_m * std::sin(a), wrapAngle(a + std::numbers::pi)};
  };
  std::vector<bool> free(static_cast<std::size_t>(n));
  int free_count = 0;
  for (int k = 0; k < n; ++k) {
    const Pose2 p = base_at(k);
    free[k] = !cspace.blocked(g.cellX(p.x_m), g.cellY(p.y_m));
    free_count += free[k];
  }
  if (free_count == 0) return std::nullopt;
  if (free_count == n) return base_at(0);

  // The widest run of free directions around the circle, walked once from just after a blocked
  // direction so that no run is split by the wrap; ties go to the first found.
  int first_blocked = 0;
  while (free[first_blocked]) ++first_blocked;
  int best_start = 0, best_len = 0, run_start = 0, run_len = 0;
  for (int i = 1; i <= n; ++i) {
    const int k = (first_blocked + i) % n;
    if (!free[k]) {
      run_len = 0;
      continue;
    }
    if (run_len++ == 0) run_start = k;
    if (run_len > best_len) {
      best_len = run_len;
      best_start = run_start;
    }
  }
  return base_at(best_start + (best_len - 1) / 2);
}

}  // namespace ab
