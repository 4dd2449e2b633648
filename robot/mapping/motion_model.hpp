// The odometry motion model of the particle filter, after ROS amcl's differential-drive model
// (Thrun, Burgard, Fox, Probabilistic Robotics, table 5.6): an odometry step as rotate-translate-
// rotate, perturbed with noise whose variance grows with the motion (alpha1..alpha4).
#pragma once

#include "robot/geom/pose2.hpp"
#include "robot/mapping/mapping_params.hpp"
#include "robot/rng/rng.hpp"

namespace ab {

struct OdometryStep {
  double rot1_rad = 0.0;  // from the old heading to the direction of travel
  double trans_m = 0.0;
  double rot2_rad = 0.0;  // from the direction of travel to the new heading
  double turn_rad() const { return wrapAngle(rot1_rad + rot2_rad); }
};

// The motion from odometry pose `before` to `after` as rot1, trans, rot2, exact for any step:
// rot1 is the true direction of travel even for a step of a few millimetres (amcl zeroes it
// below 1 cm, which moves every in-place turn's small drift along the old heading instead; the
// bearing controller turns on the spot often, and those errors added up to decimetres).
OdometryStep decomposeOdometry(const Pose2& before, const Pose2& after);

// One sample of where a particle at `pose` goes under `step`. Noise is drawn for the whole step,
// as a differential drive errs: a heading error eps_th ~ N(0, alpha1 turn^2 + alpha2 trans^2)
// and a distance error eps_t ~ N(0, alpha3 trans^2 + alpha4 turn^2), with the direction of
// travel off by eps_th / 2 (the heading error builds up over the step). Unlike amcl's per-rotation
// noise this depends on the net turn only, so a step that drifts sideways or backwards during an
// in-place turn (rot1 near +-pi/2 or pi, rot2 undoing it) gets no spurious heading noise.
// With all alphas 0 the particle moves exactly by before⁻¹ ∘ after.
Pose2 sampleMotion(const Pose2& pose, const OdometryStep& step, const LocalizationParams& params,
                   Rng& rng);

}  // namespace ab
