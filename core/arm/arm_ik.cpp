// Damped least squares IK with a joint-limit active set and seeded restarts; see arm_ik.hpp.
#include "core/arm/arm_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rng/rng.hpp"

namespace ab {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// At most 9 task rows (position, approach, finger axis): sized at run time as before, but
// stored inline, so an iteration allocates nothing.
constexpr int kMaxTaskRows = 9;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTaskRows, 1>;
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, kArmJointCount, 0, kMaxTaskRows,
                                   kArmJointCount>;
using TaskSquare =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskRows, kMaxTaskRows>;

// The stacked task: position rows, then three rows per direction constraint.
struct Task {
  TaskVector error;
  TaskJacobian jac;
  double position_error_m = 0.0;
  double angle_error_rad = 0.0;
};

Task evaluate(const ArmModel& model, const IkTarget& target, const JointVector& q, double w) {
  const ArmFrames f = forwardKinematics(model, q);
  const GraspJacobian j = graspJacobian(model, f);
  const int rows = 3 + (target.approach ? 3 : 0) + (target.finger_axis ? 3 : 0);
  Task t{TaskVector(rows), TaskJacobian(rows, kArmJointCount)};
  t.error.head<3>() = target.position_m - f.grasp.translation();
  t.jac.topRows<3>() = j.topRows<3>();
  t.position_error_m = t.error.head<3>().norm();
  int r = 3;
  // A body-fixed unit vector u turns as du/dt = ω × u = −[u]× ω.
  auto add = [&](const Eigen::Vector3d& current, const Eigen::Vector3d& wanted) {
    t.error.segment<3>(r) = w * (wanted - current);
    t.jac.middleRows<3>(r) = -w * skew(current) * j.bottomRows<3>();
    t.angle_error_rad = std::max(t.angle_error_rad, angleBetween(current, wanted));
    r += 3;
  };
  if (target.approach) add(approachAxis(f), target.approach->normalized());
  if (target.finger_axis) add(fingerAxis(f), target.finger_axis->normalized());
  return t;
}

// One DLS step restricted to the joints not pinned at a limit they are pushed against.
JointVector step(const Task& t, const JointVector& q, const JointVector& lo, const JointVector& hi,
                 std::array<bool, kArmJointCount> free, const IkOptions& o) {
  JointVector dq = JointVector::Zero();
  for (int pass = 0; pass < kArmJointCount; ++pass) {
    TaskJacobian j = t.jac;
    for (int i = 0; i < kArmJointCount; ++i)
      if (!free[i]) j.col(i).setZero();
    const TaskSquare a =
        j * j.transpose() + o.damping * o.damping * TaskSquare::Identity(j.rows(), j.rows());
    dq = j.transpose() * a.ldlt().solve(t.error);
    bool changed = false;
    for (int i = 0; i < kArmJointCount; ++i) {
      const bool out = (q[i] <= lo[i] && dq[i] < 0) || (q[i] >= hi[i] && dq[i] > 0);
      if (free[i] && out) {
        free[i] = false;
        changed = true;
      }
    }
    if (!changed) break;
  }
  const double n = dq.norm();
  if (n > o.max_step_rad) dq *= o.max_step_rad / n;
  return dq;
}

}  // namespace

IkResult solveIk(const ArmModel& model, const IkTarget& target, const JointVector& seed_q,
                 std::uint64_t rng_seed, const IkOptions& options) {
  const JointVector lo = model.lower(), hi = model.upper();
  Rng rng(rng_seed);
  IkResult best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    JointVector q = seed_q;
    if (attempt > 0) {
      for (int i = options.move_torso ? 0 : 1; i < kArmJointCount; ++i)
        q[i] = rng.uniform(lo[i], hi[i]);
    }
    q = q.cwiseMax(lo).cwiseMin(hi);
    std::array<bool, kArmJointCount> free{};
    free.fill(true);
    free[0] = options.move_torso;
    Task t = evaluate(model, target, q, options.rotation_weight_m);
    int it = 0;
    for (; it < options.max_iterations; ++it) {
      if (t.position_error_m <= options.position_tol_m &&
          t.angle_error_rad <= options.angle_tol_rad)
        break;
      q = (q + step(t, q, lo, hi, free, options)).cwiseMax(lo).cwiseMin(hi);
      t = evaluate(model, target, q, options.rotation_weight_m);
    }
    best.iterations += it;
    best.attempts = attempt + 1;
    const double cost = t.position_error_m + options.rotation_weight_m * t.angle_error_rad;
    if (cost < best_cost) {
      best_cost = cost;
      best.q = q;
      best.position_error_m = t.position_error_m;
      best.angle_error_rad = t.angle_error_rad;
    }
    if (t.position_error_m <= options.position_tol_m &&
        t.angle_error_rad <= options.angle_tol_rad) {
      best.reachable = true;
      best.q = q;
      best.position_error_m = t.position_error_m;
      best.angle_error_rad = t.angle_error_rad;
      return best;
    }
  }
  return best;
}

}  // namespace ab
