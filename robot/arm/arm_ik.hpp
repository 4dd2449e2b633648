// Inverse kinematics of the TIAGo arm for a grasp-point position target, optionally with the
// gripper's approach direction and finger axis: damped least squares with joint limits as an
// active set, deterministic random restarts from an explicit seed, and a clear "unreachable".
#pragma once

#include <cstdint>
#include <optional>

#include "robot/arm/arm_kinematics.hpp"

namespace ab {

struct IkTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // grasp point in base_link
  std::optional<Eigen::Vector3d> approach;               // wanted approachAxis() (unit), if any
  std::optional<Eigen::Vector3d> finger_axis;            // wanted fingerAxis() (unit), if any
};

struct IkOptions {
  int max_iterations = 200;  // per attempt
  int restarts = 20;         // random attempts after the seeded one
  double position_tol_m = 1e-5;
  double angle_tol_rad = 1e-4;
  double damping = 0.02;           // λ of (J Jᵀ + λ² I)
  double max_step_rad = 0.3;       // per-iteration joint step limit (norm)
  double rotation_weight_m = 0.2;  // 1 rad of direction error weighs like this many metres
  bool move_torso = false;         // false: the torso stays at the seed's value
};

struct IkResult {
  bool reachable = false;
  JointVector q = JointVector::Zero();  // the solution, or the best attempt when unreachable
  double position_error_m = 0.0;
  double angle_error_rad = 0.0;  // largest direction error
  int attempts = 0;
  int iterations = 0;  // in all attempts
};

// `seed_q` is the first initial guess (clamped to the limits; its torso value is kept unless
// options.move_torso); restarts draw initial guesses uniformly within the limits from
// ab::Rng(rng_seed), so the answer depends only on the arguments.
IkResult solveIk(const ArmModel& model, const IkTarget& target, const JointVector& seed_q,
                 std::uint64_t rng_seed, const IkOptions& options = {});

}  // namespace ab
