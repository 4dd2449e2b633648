// The robot's grasp state machine (the reference project's states): Move → Stop (both measured
// wheel speeds zero) → Arm Out → Arm Up/Down (preset) or Pre-grasp → Approach (IK) → Grab →
// [Retreat] → Arm to Basket → Drop → Move. (Retreat, ik only: back out along the approach, lifted,
// and on through arm_out, so the swing to the basket starts clear of the shelf.) It reads only
// encoder and arm readings and commands the arm.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/arm/arm_ik.hpp"
#include "core/io/arm_io.hpp"
#include "core/io/readings.hpp"
#include "core/robot/arm_params.hpp"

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
};

// A transition (state = the new state's name) or a note ("unreachable", "timeout").
struct GraspEvent {
  double t_s = 0.0;
  std::string state;
};

class GraspMachine {
 public:
  // `hold` is the arm command in force while the base moves (e.g. the basket preset);
  // `ik_seed` seeds the IK restarts (the lead derives it from the episode's Stack stream).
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
  void enter(GraspState s, double t_s);
  void target(const ArmPreset& arm);
  void targetJoints(const JointVector& q);
  bool reached(const ArmReading& arm) const;
  bool planIk(double t_s);
  void abort(double t_s, const char* why);
  void startGrab(double t_s);

  const ArmModel& model_;
  ArmParams params_;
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
