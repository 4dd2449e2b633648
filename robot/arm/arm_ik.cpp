// Damped least squares IK with a joint-limit active set and seeded restarts; see arm_ik.hpp.
#include "robot/arm/arm_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/rng/rng.hpp"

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

// The stacked task has 9 rows (position, approach, finger axis) in fixed-size storage; a
// constraint the target leaves out keeps its rows zero, which adds nothing to JᵀJ or Jᵀe.
constexpr int kTaskRows = 9;
using TaskVector = Eigen::Matrix<double, kTaskRows, 1>;
using TaskJacobian = Eigen::Matrix<double, kTaskRows, kArmJointCount>;
using JointSquare = Eigen::Matrix<double, kArmJointCount, kArmJointCount>;

// The stacked task: position rows, then three rows per direction constraint.
struct Task {
  TaskVector error = TaskVector::Zero();
  TaskJacobian jac = TaskJacobian::Zero();
  double position_error_m = 0.0;
  double angle_error_rad = 0.0;
};

Task evaluate(const ArmModel& model, const IkTarget& target, const JointVector& q, double w) {
  const ArmFrames f = forwardKinematics(model, q);
  const GraspJacobian j = graspJacobian(model, f);
  Task t;
  t.error.head<3>() = target.position_m - f.grasp.translation();
  t.jac.topRows<3>() = j.topRows<3>();
  t.position_error_m = t.error.head<3>().norm();
  int r = 3;
  // A body-fixed unit vector u turns as du/dt = ω × u = −[u]× ω.
  auto add = [&](const Eigen::Vector3d& current, const Eigen::Vector3d& wanted) {
    t.error.segment<3>(r) = w * (wanted - current);
    t.jac.middleRows<3>(r).noalias() = (-w * skew(current)).lazyProduct(j.bottomRows<3>());
    t.angle_error_rad = std::max(t.angle_error_rad, angleBetween(current, wanted));
    r += 3;
  };
  if (target.approach) add(approachAxis(f), target.approach->normalized());
  if (target.finger_axis) add(fingerAxis(f), target.finger_axis->normalized());
  return t;
}

// One damped least squares step restricted to the joints not pinned at a limit they are pushed
// against. Solved in joint space, dq = (JᵀJ + λ²I)⁻¹ Jᵀe, which equals Jᵀ(JJᵀ + λ²I)⁻¹ e: an 8×8
// Cholesky (torso and 7 arm joints) for the 9 task rows. A pinned joint is a zero column of J, i.e.
// a zero row and column of JᵀJ and a zero entry of Jᵀe, so the products are formed once per step
// and each active-set pass only masks them; the pinned joint's step comes out exactly zero.
JointVector step(const Task& t, const JointVector& q, const JointVector& lo, const JointVector& hi,
                 std::array<bool, kArmJointCount> free, const IkOptions& o) {
  const JointSquare jtj = t.jac.transpose().lazyProduct(t.jac);
  const JointVector jte = t.jac.transpose().lazyProduct(t.error);
  const double damping_sq = o.damping * o.damping;
  JointVector dq = JointVector::Zero();
  for (int pass = 0; pass < kArmJointCount; ++pass) {
    JointSquare a = jtj;
    JointVector b = jte;
    for (int i = 0; i < kArmJointCount; ++i)
      if (!free[i]) {
        a.row(i).setZero();
        a.col(i).setZero();
        b[i] = 0.0;
      }
    a.diagonal().array() += damping_sq;
    dq = a.llt().solve(b);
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
