// The grasp state machine; see grasp_machine.hpp.
#include "core/arm/grasp_machine.hpp"

#include <cmath>

#include "core/rng/rng.hpp"

namespace ab {

const char* graspStateName(GraspState s) {
  switch (s) {
    case GraspState::Move:
      return "move";
    case GraspState::Stop:
      return "stop";
    case GraspState::ArmOut:
      return "arm_out";
    case GraspState::ArmUp:
      return "arm_up";
    case GraspState::ArmDown:
      return "arm_down";
    case GraspState::PreGrasp:
      return "pre_grasp";
    case GraspState::Approach:
      return "approach";
    case GraspState::Grab:
      return "grab";
    case GraspState::Retreat:
      return "retreat";
    case GraspState::ArmToBasket:
      return "arm_to_basket";
    case GraspState::Drop:
      return "drop";
  }
  return "?";
}

GraspMachine::GraspMachine(const ArmModel& model, const ArmParams& params, const ArmCommand& hold,
                           std::uint64_t ik_seed)
    : model_(model), params_(params), ik_seed_(ik_seed), cmd_(hold) {}

void GraspMachine::enter(GraspState s, double t_s) {
  state_ = s;
  entered_s_ = t_s;
  events_.push_back({t_s, graspStateName(s)});
}

void GraspMachine::target(const ArmPreset& arm) {
  cmd_.joints[0] = params_.torso_m;
  for (int i = 0; i < 7; ++i) cmd_.joints[i + 1] = arm[i];
}

void GraspMachine::targetJoints(const JointVector& q) { cmd_.joints = toJointArray(q); }

bool GraspMachine::reached(const ArmReading& arm) const {
  if (arm.moving) return false;
  for (int i = 0; i < kArmJointCount; ++i)
    if (std::abs(arm.joints[i] - cmd_.joints[i]) > params_.joint_tolerance_rad) return false;
  return true;
}

void GraspMachine::begin(const GraspRequest& request, double t_s) {
  request_ = request;
  have_prev_ = false;
  enter(GraspState::Stop, t_s);
}

void GraspMachine::abort(double t_s, const char* why) {
  events_.push_back({t_s, why});
  target(params_.basket);
  enter(GraspState::ArmToBasket, t_s);
}

// IK waypoints for a horizontal approach along request_.approach_base: the pre-grasp point
// pre_grasp_offset_m back from the block, approach_steps points on the line to the block, and
// a retreat to the pre-grasp point lifted by lift_m, then to arm_out. Each solve is seeded from the
// previous solution so the arm stays in one IK branch.
bool GraspMachine::planIk(double) {
  Eigen::Vector3d a = request_.approach_base;
  a.z() = 0.0;
  if (a.norm() < 1e-9) return false;
  a.normalize();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d block = request_.block_base_m;
  IkOptions options;
  options.restarts = params_.ik_restarts;
  int calls = 0;
  auto solve = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& finger,
                   const JointVector& seed) {
    IkTarget t{p, a, finger};
    const std::uint64_t s = splitmix64(ik_seed_ ^ splitmix64(1000u * plans_ + calls++));
    return solveIk(model_, t, seed, s, options);
  };
  const JointVector start = toJointVector(cmd_.joints);
  // Fingers close horizontally; either sign of the closing axis will do.
  Eigen::Vector3d finger = up.cross(a).normalized();
  IkResult pre = solve(block - params_.pre_grasp_offset_m * a, finger, start);
  if (!pre.reachable) {
    finger = -finger;
    pre = solve(block - params_.pre_grasp_offset_m * a, finger, start);
  }
  if (!pre.reachable) return false;
  path_ = {pre.q};
  for (int k = 1; k <= params_.approach_steps; ++k) {
    const double back = params_.pre_grasp_offset_m * (1.0 - double(k) / params_.approach_steps);
    const IkResult r = solve(block - back * a, finger, path_.back());
    if (!r.reachable) return false;
    path_.push_back(r.q);
  }
  const IkResult lift =
      solve(block - params_.pre_grasp_offset_m * a + params_.lift_m * up, finger, pre.q);
  JointVector out = start;
  for (int i = 0; i < 7; ++i) out[i + 1] = params_.arm_out[i];
  retreat_ = {lift.reachable ? lift.q : pre.q, out};
  ++plans_;
  return true;
}

void GraspMachine::startGrab(double t_s) {
  cmd_.finger_m = 0.0;
  ++attempts_;
  enter(GraspState::Grab, t_s);
}

ArmCommand GraspMachine::step(const EncoderReading& enc, const ArmReading& arm) {
  const double t = enc.t_s;
  const double elapsed = t - entered_s_;
  switch (state_) {
    case GraspState::Move:
      break;
    case GraspState::Stop: {
      bool stopped = false;
      if (have_prev_ && enc.t_s > prev_.t_s) {
        const double dt = enc.t_s - prev_.t_s;
        stopped = std::abs(enc.left_rad - prev_.left_rad) / dt <= params_.stop_speed_tol_rad_s &&
                  std::abs(enc.right_rad - prev_.right_rad) / dt <= params_.stop_speed_tol_rad_s;
      }
      if (stopped) {
        target(params_.arm_out);
        cmd_.finger_m = params_.finger_open_m;
        enter(GraspState::ArmOut, t);
      } else if (elapsed > params_.stop_timeout_s) {
        events_.push_back({t, "timeout"});
        enter(GraspState::Move, t);
      }
      break;
    }
    case GraspState::ArmOut:
      if (!reached(arm)) break;
      if (params_.strategy == ArmStrategy::Preset) {
        const bool high = request_.level == ShelfLevel::High;
        target(high ? params_.grab_high : params_.grab_low);
        enter(high ? GraspState::ArmUp : GraspState::ArmDown, t);
      } else if (planIk(t)) {
        path_index_ = 0;
        targetJoints(path_[0]);
        enter(GraspState::PreGrasp, t);
      } else {
        abort(t, "unreachable");
      }
      break;
    case GraspState::PreGrasp:
    case GraspState::Approach:
      if (!reached(arm)) break;
      if (++path_index_ < path_.size()) {
        targetJoints(path_[path_index_]);
        if (state_ == GraspState::PreGrasp) enter(GraspState::Approach, t);
      } else {
        startGrab(t);
      }
      break;
    case GraspState::ArmUp:
    case GraspState::ArmDown:
      if (reached(arm)) startGrab(t);
      break;
    case GraspState::Grab:
      if (arm.gripper_stalled || arm.finger_m <= 1e-4 || elapsed > params_.gripper_timeout_s) {
        last_believed_ = arm.gripper_stalled;
        believed_ += last_believed_ ? 1 : 0;
        if (params_.strategy == ArmStrategy::Ik) {
          path_index_ = 0;
          targetJoints(retreat_[0]);
          enter(GraspState::Retreat, t);
        } else {
          target(params_.basket);
          enter(GraspState::ArmToBasket, t);
        }
      }
      break;
    case GraspState::Retreat:
      if (!reached(arm)) break;
      if (++path_index_ < retreat_.size()) {
        targetJoints(retreat_[path_index_]);
      } else {
        target(params_.basket);
        enter(GraspState::ArmToBasket, t);
      }
      break;
    case GraspState::ArmToBasket:
      if (!reached(arm)) break;
      cmd_.finger_m = params_.finger_open_m;
      enter(GraspState::Drop, t);
      break;
    case GraspState::Drop:
      if (arm.finger_m >= params_.finger_open_m - 1e-4 || elapsed > params_.gripper_timeout_s)
        enter(GraspState::Move, t);
      break;
  }
  // Any arm move that does not finish in time gives up this grasp and stows the arm.
  const bool arm_move = state_ != GraspState::Move && state_ != GraspState::Stop &&
                        state_ != GraspState::Grab && state_ != GraspState::Drop;
  if (arm_move && t - entered_s_ > params_.move_timeout_s) {
    if (state_ == GraspState::ArmToBasket) {
      events_.push_back({t, "timeout"});
      enter(GraspState::Move, t);
    } else {
      abort(t, "timeout");
    }
  }
  prev_ = enc;
  have_prev_ = true;
  return cmd_;
}

}  // namespace ab
