// The odometry motion model of ROS amcl's differential-drive model (Thrun, Burgard, Fox,
// Probabilistic Robotics, table 5.6): an odometry step as rotate-translate-rotate, each part
// perturbed with noise whose variance grows with the motion (alpha1..alpha4).
#pragma once

#include "core/geom/pose2.hpp"
#include "core/rng/rng.hpp"
#include "core/scenario/mapping_params.hpp"

namespace ab {

struct OdometryStep {
  double rot1_rad = 0.0;
  double trans_m = 0.0;
  double rot2_rad = 0.0;
};

// The motion from odometry pose `before` to `after` as rot1, trans, rot2. Below 1 cm of travel
// rot1 is 0 (the heading of a tiny translation is noise), as in amcl.
OdometryStep decomposeOdometry(const Pose2& before, const Pose2& after);

// One sample of where a particle at `pose` goes under `step`. A rotation's noise uses its
// distance to the nearer of 0 and pi, so driving backwards is not counted as a half turn.
Pose2 sampleMotion(const Pose2& pose, const OdometryStep& step, const LocalizationParams& params,
                   Rng& rng);

}  // namespace ab
