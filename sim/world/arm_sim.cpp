// The simulated arm, gripper and grasp outcome; see arm_sim.hpp.
#include "sim/world/arm_sim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ab {
namespace {

// Webots' default position controller for a motor (its controlPID's P).
constexpr double kWebotsPositionGain_1_s = 10.0;

}  // namespace

ArmSim::ArmSim(const ArmModel& model, const ArmPhysicsParams& physics, const World& world,
               const JointVector& q0, double finger0_m)
    : model_(model),
      physics_(physics),
      world_(world),
      solids_(worldSolids(world, physics.board_thickness_m)),
      accel_(accelerationLimits(model, physics.accel_time_s)),
      q_(q0.cwiseMax(model.lower()).cwiseMin(model.upper())),
      traj_(q_, q_, model.velocity(), accel_),
      finger_m_(std::clamp(finger0_m, 0.0, model.finger_max_m)),
      finger_target_m_(finger_m_),
      fates_(world.blocks.size(), BlockFate::OnShelf) {
  finger_speed_m_s_ = model.finger_speed_m_s;
  for (const Block& b : world.blocks)
    centers_.emplace_back(b.center_m[0], b.center_m[1], b.center_m[2]);
}

void ArmSim::command(const ArmCommand& cmd, double t_s) {
  const JointVector target =
      toJointVector(cmd.joints).cwiseMax(model_.lower()).cwiseMin(model_.upper());
  tracking_ = cmd.joint_speed.has_value();
  if (tracking_) {
    track_target_ = target;
    track_speed_ = toJointVector(*cmd.joint_speed).cwiseAbs().cwiseMin(model_.velocity());
    traj_ = ArmTrajectory(q_, q_, model_.velocity(), accel_);  // at rest once tracking ends
  } else if (target != traj_.to()) {
    traj_ = ArmTrajectory(q_, target, model_.velocity(), accel_);
    traj_start_s_ = t_s;
  }
  finger_speed_m_s_ = cmd.finger_speed_m_s > 0.0
                          ? std::min(cmd.finger_speed_m_s, model_.finger_speed_m_s)
                          : model_.finger_speed_m_s;
  const double f = std::clamp(cmd.finger_m, 0.0, model_.finger_max_m);
  if (f > finger_target_m_) {
    // Opening: a held block will be let go and a new approach begins.
    collided_since_open_ = false;
    closing_checked_ = false;
  }
  finger_target_m_ = f;
}

bool ArmSim::touching(const JointVector& q, const Eigen::Isometry3d& base,
                      const std::vector<int>& near) {
  // The capsules in base_link depend only on the joints and fingers: an arm at rest (most of an
  // episode) reuses them. Mapping them into the world afterwards gives the same bits as mapping
  // every point on the way (Identity * p == p exactly, and base is applied last either way).
  if (!caps_valid_ || q != caps_q_ || finger_m_ != caps_finger_m_) {
    base_caps_ =
        armCapsules(model_, forwardKinematics(model_, q), finger_m_, Eigen::Isometry3d::Identity());
    caps_q_ = q;
    caps_finger_m_ = finger_m_;
    caps_valid_ = true;
  }
  // The capsules in the world and their joint bounds: a solid outside those bounds touches no
  // capsule, which drops most of the `near` solids with one box test instead of one per
  // capsule (this ran ~60 capsule tests per physics step before). The first capsule that
  // overlaps, in order, is the one reported, as without the filter.
  world_caps_.clear();
  Eigen::AlignedBox3d reach;
  for (Capsule c : base_caps_) {
    c.a_m = base * c.a_m;
    c.b_m = base * c.b_m;
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(c.radius_m);
    reach.extend(c.a_m.cwiseMin(c.b_m) - r);
    reach.extend(c.a_m.cwiseMax(c.b_m) + r);
    world_caps_.push_back(c);
  }
  touched_solids_.clear();
  for (int j : near)
    if (solids_[j].bounds.intersects(reach)) touched_solids_.push_back(j);
  if (touched_solids_.empty()) return false;
  for (const Capsule& c : world_caps_)
    for (int j : touched_solids_)
      if (overlaps(c, solids_[j])) {
        last_link_ = c.link;
        return true;
      }
  return false;
}

void ArmSim::step(double t_s, double dt_s, const Pose2& true_base) {
  base_ = true_base;
  const Eigen::Isometry3d base = baseInWorld(model_, true_base);
  // Only solids within the arm's reach of the base can be hit (the arm spans < 1.3 m).
  const Eigen::Vector3d c = base.translation();
  const Eigen::AlignedBox3d reach(c - Eigen::Vector3d(1.4, 1.4, 1.0),
                                  c + Eigen::Vector3d(1.4, 1.4, 2.0));
  std::vector<int>& near = near_solids_;
  near.clear();
  for (int j = 0; j < static_cast<int>(solids_.size()); ++j)
    if (solids_[j].bounds.intersects(reach)) near.push_back(j);

  // Tracking (Webots' motors): one step of the P controller, each joint capped at its speed.
  const JointVector q_start = q_;
  const JointVector q_end = tracking_
                                ? JointVector(q_ + (kWebotsPositionGain_1_s * (track_target_ - q_))
                                                           .cwiseMax(-track_speed_)
                                                           .cwiseMin(track_speed_) *
                                                       dt_s)
                                : traj_.sample(t_s + dt_s - traj_start_s_);
  const double dq = (q_end - q_).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(dq / physics_.collision_step_rad)));
  bool touched = false;
  for (int k = 1; k <= n; ++k) {
    const double t = t_s + dt_s * k / n;
    const JointVector q = k == n      ? q_end
                          : tracking_ ? JointVector(q_start + (q_end - q_start) * k / n)
                                      : traj_.sample(t - traj_start_s_);
    touched = touched || touching(q, base, near);
  }
  q_ = q_end;
  moveFingers(t_s, dt_s, true_base);
  touched = touched || touching(q_, base, near);
  if (touched) collided_since_open_ = true;
  if (touched && !in_contact_) ++collisions_;
  in_contact_ = touched;
  t_s_ = t_s + dt_s;
}

void ArmSim::moveFingers(double t_s, double dt_s, const Pose2& base) {
  if (held_ >= 0 && finger_target_m_ > finger_m_) release(base);
  if (finger_target_m_ < finger_m_ && !closing_checked_) startClosing(t_s, base);
  if (stalled_) return;  // closed on the block
  const double step = finger_speed_m_s_ * dt_s;
  finger_m_ += std::clamp(finger_target_m_ - finger_m_, -step, step);
  if (held_ >= 0) {
    // Closing onto the taken block: the fingers stop at its faces.
    const double contact = 0.5 * world_.blocks[held_].size_m - model_.finger_inner_offset_m;
    if (finger_m_ <= contact) {
      finger_m_ = contact;
      stalled_ = true;
    }
  }
}

void ArmSim::startClosing(double t_s, const Pose2& base) {
  closing_checked_ = true;
  if (held_ >= 0) return;
  const Eigen::Isometry3d grasp_world =
      baseInWorld(model_, base) * forwardKinematics(model_, q_).grasp;
  const double gap = 2.0 * (finger_m_ + model_.finger_inner_offset_m);
  GraspOutcome out;
  out.t_s = t_s;
  out.miss_m = std::numeric_limits<double>::infinity();
  int taken = -1;
  for (int i = 0; i < static_cast<int>(centers_.size()); ++i) {
    if (fates_[i] != BlockFate::OnShelf) continue;
    const Eigen::Vector3d local = grasp_world.inverse() * centers_[i];
    const double d = local.norm();
    if (d < out.miss_m) {
      out.miss_m = d;
      out.block = i;
    }
    const double size = world_.blocks[i].size_m;
    const double half_length = model_.grasp_in_front_m.z() - model_.finger_tip_z_m;
    const bool between = std::abs(local.x()) <= 0.5 * (gap - size) &&
                         std::abs(local.y()) <= physics_.grasp_tolerance_m &&
                         local.z() >= -(half_length + 0.5 * size - physics_.min_finger_contact_m) &&
                         local.z() <= half_length - 0.5 * size;
    if (between && taken < 0) taken = i;
  }
  const bool wide = out.block >= 0 && gap >= world_.blocks[out.block].size_m;
  if (taken >= 0 && !collided_since_open_) {
    out.success = true;
    out.block = taken;
    out.reason = "ok";
    held_ = taken;
    fates_[taken] = BlockFate::Held;
    held_offset_ = grasp_world.inverse() * centers_[taken];
  } else {
    out.reason = taken >= 0 ? "collision" : (wide ? "miss" : "not_open");
  }
  outcomes_.push_back(out);
}

void ArmSim::release(const Pose2& base) {
  const Eigen::Isometry3d base_world = baseInWorld(model_, base);
  const Eigen::Vector3d world_c = base_world * forwardKinematics(model_, q_).grasp * held_offset_;
  const Eigen::Vector3d in_base = base_world.inverse() * world_c;
  const double inset = physics_.basket_half_size_m - 0.5 * world_.blocks[held_].size_m;
  const bool over = std::abs(in_base.x() - physics_.basket_center_m[0]) <= inset &&
                    std::abs(in_base.y() - physics_.basket_center_m[1]) <= inset &&
                    in_base.z() >= physics_.basket_bottom_z_m &&
                    in_base.z() <= physics_.basket_rim_z_m + 0.3;
  fates_[held_] = over ? BlockFate::InBasket : BlockFate::Dropped;
  centers_[held_] = world_c;
  held_ = -1;
  stalled_ = false;
}

ArmReading ArmSim::reading() const {
  ArmReading r;
  r.t_s = t_s_;
  r.joints = toJointArray(q_);
  r.finger_m = finger_m_;
  r.moving = tracking_ ? (track_target_ - q_).cwiseAbs().maxCoeff() > 1e-4
                       : t_s_ - traj_start_s_ < traj_.duration_s();
  r.gripper_stalled = stalled_;
  return r;
}

int ArmSim::blocksInBasket() const {
  return static_cast<int>(std::count(fates_.begin(), fates_.end(), BlockFate::InBasket));
}

Eigen::Vector3d ArmSim::blockCenter(int i) const {
  if (i != held_) return centers_[i];
  return baseInWorld(model_, base_) * forwardKinematics(model_, q_).grasp * held_offset_;
}

}  // namespace ab
