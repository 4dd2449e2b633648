// The grasp state machine; see grasp_machine.hpp.
#include "robot/arm/grasp_machine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "robot/rng/rng.hpp"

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

std::span<const ArmStrategyInfo> armStrategies() {
  static constexpr std::array<ArmStrategyInfo, 2> kStrategies{{
      {"preset", "the reference project's joint presets (arm.presets.*), grab_high or grab_low",
       &GraspMachine::reachByPreset, &GraspMachine::leaveToBasket},
      {"ik",
       "inverse kinematics to the seen block: pre-grasp, straight approach, lift and retreat "
       "(arm.pre_grasp_offset_m, arm.approach_steps, arm.lift_m, arm.ik_restarts)",
       &GraspMachine::reachByIk, &GraspMachine::leaveByRetreat},
  }};
  return kStrategies;
}

const ArmStrategyInfo* findArmStrategy(std::string_view name) {
  for (const ArmStrategyInfo& s : armStrategies())
    if (s.name == name) return &s;
  return nullptr;
}

GraspMachine::GraspMachine(const ArmModel& model, const ArmParams& params, const ArmCommand& hold,
                           std::uint64_t ik_seed)
    : model_(model),
      params_(params),
      strategy_(findArmStrategy(params.strategy)),
      ik_seed_(ik_seed),
      cmd_(hold) {
  if (!strategy_) throw std::invalid_argument("unknown arm strategy '" + params.strategy + "'");
}

void GraspMachine::reachByPreset(double t_s) {
  const bool high = request_.level == ShelfLevel::High;
  target(high ? params_.grab_high : params_.grab_low);
  enter(high ? GraspState::ArmUp : GraspState::ArmDown, t_s);
}

void GraspMachine::reachByIk(double t_s) {
  if (!planIk(t_s)) {
    abort(t_s, "unreachable");
    return;
  }
  path_index_ = 0;
  targetJoints(path_[0]);
  enter(GraspState::PreGrasp, t_s);
}

void GraspMachine::leaveToBasket(double t_s) {
  target(params_.basket);
  enter(GraspState::ArmToBasket, t_s);
}

void GraspMachine::leaveByRetreat(double t_s) {
  path_index_ = 0;
  targetJoints(retreat_[0]);
  enter(GraspState::Retreat, t_s);
}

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

bool GraspMachine::pathClear(const std::vector<JointVector>& path) const {
  // The moves are straight lines in joint space (ArmTrajectory): sampled every kStepRad of the
  // largest joint's travel (a finger can dip into a board for a few hundredths of a radian at
  // the end of a swing), each sample's capsules tested against the solids.
  constexpr double kStepRad = 0.01;
  JointVector from = toJointVector(cmd_.joints);
  for (const JointVector& to : path) {
    const double dq = (to - from).cwiseAbs().maxCoeff();
    const int n = std::max(1, static_cast<int>(std::ceil(dq / kStepRad)));
    for (int k = 1; k <= n; ++k) {
      const JointVector q = from + (to - from) * (static_cast<double>(k) / n);
      const std::vector<Capsule> caps =
          armCapsules(model_, forwardKinematics(model_, q), params_.finger_open_m,
                      Eigen::Isometry3d::Identity());
      if (firstCollision(caps, request_.obstacles_base)) return false;
    }
    from = to;
  }
  return true;
}

// IK waypoints for a horizontal approach along request_.approach_base: the pre-grasp point
// pre_grasp_offset_m back from the block (further when solids must be cleared), approach_steps
// points on the line to the block, and a retreat to the pre-grasp point lifted by lift_m, then to
// arm_out. Each solve is seeded from the previous solution so the arm stays in one IK branch.
bool GraspMachine::planIk(double) {
  Eigen::Vector3d a = request_.approach_base;
  a.z() = 0.0;
  if (a.norm() < 1e-9) return false;
  a.normalize();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d block = request_.block_base_m;
  IkOptions options;
  options.restarts = params_.ik_restarts;
  options.move_torso = request_.move_torso;
  int calls = 0;
  auto solve = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& finger,
                   const JointVector& seed) {
    IkTarget t{p, a, finger};
    const std::uint64_t s = splitmix64(ik_seed_ ^ splitmix64(1000u * plans_ + calls++));
    return solveIk(model_, t, seed, s, options);
  };
  const JointVector start = toJointVector(cmd_.joints);
  const bool check = !request_.obstacles_base.empty();
  // Each try draws new IK restarts (the seed counts the calls): another arm configuration for
  // the same gripper poses, whose swing from arm_out may clear the board the last one crossed.
  // With solids to clear, the first half of the tries start the approach kClearExtra_m further
  // out: a swing ending just outside the front edge (a deep block's pre-grasp point) often
  // dips a finger into the board it ends above, one ending further out rarely does.
  for (int attempt = 0; attempt < (check ? kCollisionFreeTries : 1); ++attempt) {
    const double offset = params_.pre_grasp_offset_m +
                          (check && attempt < kCollisionFreeTries / 2 ? kClearExtra_m : 0.0);
    // The approach's IK points at the spacing of the standard approach (or closer).
    const int steps = static_cast<int>(
        std::ceil(params_.approach_steps * offset / params_.pre_grasp_offset_m - 1e-9));
    // Fingers close horizontally; either sign of the closing axis will do.
    Eigen::Vector3d finger = up.cross(a).normalized();
    if (attempt % 2 == 1) finger = -finger;
    IkResult pre = solve(block - offset * a, finger, start);
    if (!pre.reachable) {
      finger = -finger;
      pre = solve(block - offset * a, finger, start);
    }
    if (!pre.reachable) continue;
    std::vector<JointVector> path = {pre.q};
    bool reachable = true;
    for (int k = 1; k <= steps && reachable; ++k) {
      const double back = offset * (1.0 - double(k) / steps);
      const IkResult r = solve(block - back * a, finger, path.back());
      reachable = r.reachable;
      if (reachable) path.push_back(r.q);
    }
    if (!reachable || (check && !pathClear(path))) continue;
    path_ = std::move(path);
    const IkResult lift = solve(block - offset * a + params_.lift_m * up, finger, pre.q);
    JointVector out = start;
    for (int i = 0; i < 7; ++i) out[i + 1] = params_.arm_out[i];
    retreat_ = {lift.reachable ? lift.q : pre.q, out};
    ++plans_;
    return true;
  }
  return false;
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
      if (reached(arm)) (this->*strategy_->reach)(t);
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
        (this->*strategy_->leave)(t);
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
