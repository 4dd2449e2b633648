// The robot's grasp state machine (the reference project's states): Move → Stop (both measured
// wheel speeds zero) → Arm Out → Arm Up/Down (preset) or Pre-grasp → Approach (IK) → Grab →
// [Retreat] → Arm to Basket → Drop → Move. (Retreat, ik only: back out along the approach, lifted,
// and on through arm_out, so the swing to the basket starts clear of the shelf.) It reads only
// encoder and arm readings and commands the arm.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "robot/api/arm_io.hpp"
#include "robot/api/readings.hpp"
#include "robot/arm/arm_collision.hpp"
#include "robot/arm/arm_ik.hpp"
#include "robot/arm/arm_params.hpp"

namespace ab {

enum class GraspState {
  Move,
  Stop,
  ArmOut,
  ArmUp,
  ArmDown,
  PreGrasp,
  Approach,
  Grab,
  Retreat,
  ArmToBasket,
  Drop
};
const char* graspStateName(GraspState s);  // "move", "stop", "arm_out", "arm_up", ...

enum class ShelfLevel { High, Low };

struct GraspRequest {
  ShelfLevel level = ShelfLevel::High;  // preset: grab_high or grab_low
  // ik: the believed block centre in base_link and the horizontal direction pointing into the
  // shelf (the gripper approaches along it; its fingers close horizontally).
  Eigen::Vector3d block_base_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach_base = Eigen::Vector3d::UnitY();
  // ik: the store's solids near the block in base_link (as the robot believes them). When given,
  // only a plan whose every move (the swing from arm_out to the pre-grasp point, the approach)
  // keeps the arm clear of them is taken, from up to kCollisionFreeTries IK solutions (the first
  // half with a longer approach); none clear is "unreachable". Empty: no check (the first IK
  // solution is taken, as before).
  std::vector<SolidBox> obstacles_base;
  bool move_torso = false;  // ik: the torso lift may move (reaches lower boards from further out)
};

// A transition (state = the new state's name) or a note ("unreachable", "timeout").
struct GraspEvent {
  double t_s = 0.0;
  std::string state;
};

class GraspMachine;

// One way of grasping (arm.strategy): its scenario spelling, what it does in one line, and the
// two steps of the machine it decides: on reaching arm_out, towards the block; once the gripper
// has closed, towards the basket.
struct ArmStrategyInfo {
  std::string_view name;
  std::string_view meaning;
  void (GraspMachine::*reach)(double t_s);
  void (GraspMachine::*leave)(double t_s);
};

// The strategies in the order the key reference lists them; the strategy `name`, nullptr when
// none.
std::span<const ArmStrategyInfo> armStrategies();
const ArmStrategyInfo* findArmStrategy(std::string_view name);

class GraspMachine {
 public:
  // IK solutions tried for a plan clear of GraspRequest::obstacles_base.
  static constexpr int kCollisionFreeTries = 8;
  // The longer approach of the first half of those tries: this much beyond pre_grasp_offset_m.
  static constexpr double kClearExtra_m = 0.15;

  // `hold` is the arm command in force while the base moves (e.g. the basket preset);
  // `ik_seed` seeds the IK restarts (the stack derives it from the episode's Stack stream).
  // Throws std::invalid_argument when params.strategy is not a strategy of armStrategies().
  GraspMachine(const ArmModel& model, const ArmParams& params, const ArmCommand& hold,
               std::uint64_t ik_seed);

  // Starts a grasp: Move → Stop. The mission must command zero wheel speeds until idle().
  void begin(const GraspRequest& request, double t_s);
  // One control step: the latest encoder and arm readings in, the arm command out.
  ArmCommand step(const EncoderReading& encoders, const ArmReading& arm);

  GraspState state() const { return state_; }
  bool idle() const { return state_ == GraspState::Move; }
  const ArmCommand& command() const { return cmd_; }
  const std::vector<GraspEvent>& events() const { return events_; }
  int attempts() const { return attempts_; }        // closings of the gripper
  int believedGrasps() const { return believed_; }  // closings that stalled on something
  bool lastGraspBelieved() const { return last_believed_; }

 private:
  friend std::span<const ArmStrategyInfo> armStrategies();
  // The strategies' steps: preset grab_high/grab_low or the IK plan's pre-grasp; straight to
  // the basket or back out along the approach first.
  void reachByPreset(double t_s);
  void reachByIk(double t_s);
  void leaveToBasket(double t_s);
  void leaveByRetreat(double t_s);
  void enter(GraspState s, double t_s);
  void target(const ArmPreset& arm);
  void targetJoints(const JointVector& q);
  bool reached(const ArmReading& arm) const;
  bool planIk(double t_s);
  // Whether the straight joint moves through `path` (from the arm's commanded joints) keep the
  // arm clear of request_.obstacles_base.
  bool pathClear(const std::vector<JointVector>& path) const;
  void abort(double t_s, const char* why);
  void startGrab(double t_s);

  const ArmModel& model_;
  ArmParams params_;
  const ArmStrategyInfo* strategy_;
  std::uint64_t ik_seed_;
  GraspRequest request_;
  GraspState state_ = GraspState::Move;
  double entered_s_ = 0.0;
  ArmCommand cmd_;
  std::vector<GraspEvent> events_;
  bool have_prev_ = false;
  EncoderReading prev_;
  std::vector<JointVector> path_;  // ik: pre-grasp, approach waypoints .. grasp, then retreat
  std::size_t path_index_ = 0;
  std::vector<JointVector> retreat_;  // ik: lifted pre-grasp, then arm_out (clear of the shelf)
  int attempts_ = 0;
  int believed_ = 0;
  bool last_believed_ = false;
  int plans_ = 0;
};

}  // namespace ab
