// Where the base should stand to grasp a block it believes in: a pose in free configuration
// space at the arm's working distance, facing the block from the open side of its shelf.
#pragma once

#include <optional>

#include "core/geom/grid_map.hpp"
#include "core/geom/pose2.hpp"

namespace ab {

struct PregraspParams {
  double standoff_m = 0.75;  // horizontal distance base centre → block the arm reaches best
  int directions = 72;       // candidate approach directions around the block
};

// Candidates stand on a circle of radius standoff_m around the block, facing it. The free ones
// form arcs (the aisle side of a shelf); the answer is the middle of the widest free arc, which
// faces the shelf front squarely without knowing where the front is. `cspace` is the inflated
// map the planner uses (1 = the base cannot stand there). nullopt: no free candidate.
std::optional<Pose2> choosePregraspPose(double block_x_m, double block_y_m,
                                        const BinaryGrid& cspace, const PregraspParams& params);

}  // namespace ab
