// What the world does with the arm: the true joint state following commanded targets along
// timed profiles, the gripper's fingers, collisions of the arm with the store, and the grasp
// outcome against the true blocks (held, dropped in the basket, or left where they were).
#pragma once

#include <string>
#include <vector>

#include "robot/api/arm_io.hpp"
#include "robot/arm/arm_collision.hpp"
#include "robot/arm/arm_params.hpp"
#include "robot/arm/arm_trajectory.hpp"
#include "sim/scenario/arm_physics_params.hpp"
#include "sim/scenario/world.hpp"

namespace ab {

enum class BlockFate { OnShelf, Held, InBasket, Dropped };

// One closing of an open gripper: did it take a block, and if not why.
struct GraspOutcome {
  double t_s = 0.0;
  bool success = false;
  int block = -1;       // the block taken, or the nearest block when the grasp failed
  double miss_m = 0.0;  // nearest block centre to the grasp point
  std::string reason;   // "ok", "miss" (no block between the fingers), "collision" (a link hit
                        // the store since the gripper last opened), "not_open" (gap too small)
};

// The grasp rule. When the fingers start closing from a gap g (between their inner faces), a
// block of size s is taken when its centre c, in the grasp frame (x = closing axis, y = finger
// width, z = along the fingers, towards the palm), satisfies
//   |c.x| ≤ (g − s)/2                      both fingers outside it: open around it,
//   |c.y| ≤ arm.physics.grasp_tolerance_m   within the finger plates' width,
//   −(L/2 + s/2 − m) ≤ c.z ≤ L/2 − s/2      the block overlaps the plates' length L by at least
//                                           m = min_finger_contact_m and does not enter the palm,
// (the block is judged as a cube aligned with the gripper), and no arm capsule overlapped a
// solid of the store since the gripper was last commanded open. The fingers then stop on the
// block (gripper_stalled) and the block moves with the gripper. Opening the gripper releases
// it: in the basket when its centre is within the basket's footprint (inset by half the block)
// and between the basket's bottom and rim + 0.3 m, else it falls to the floor (Dropped).
class ArmSim {
 public:
  ArmSim(const ArmModel& model, const ArmPhysicsParams& physics, const World& world,
         const JointVector& q0, double finger0_m);

  // A new joint target restarts the profile from the current position at t_s (the real
  // controller's velocity continuity is not modelled; the grasp machine waits for each move).
  void command(const ArmCommand& cmd, double t_s);
  // Advances from t_s to t_s + dt_s with the base at its true pose.
  void step(double t_s, double dt_s, const Pose2& true_base);
  ArmReading reading() const;

  // Ground truth, for scores and traces.
  const JointVector& joints() const { return q_; }
  double fingerM() const { return finger_m_; }
  const std::vector<BlockFate>& blockFates() const { return fates_; }
  int heldBlock() const { return held_; }
  int blocksInBasket() const;
  const std::vector<GraspOutcome>& graspOutcomes() const { return outcomes_; }
  int collisions() const { return collisions_; }  // contacts begun (free → touching)
  const std::string& lastCollisionLink() const { return last_link_; }
  // The block's true centre (moves while held).
  Eigen::Vector3d blockCenter(int i) const;

 private:
  void moveFingers(double t_s, double dt_s, const Pose2& base);
  void startClosing(double t_s, const Pose2& base);
  void release(const Pose2& base);
  bool touching(const JointVector& q, const Eigen::Isometry3d& base, const std::vector<int>& near);

  const ArmModel& model_;
  ArmPhysicsParams physics_;
  const World& world_;
  std::vector<SolidBox> solids_;
  JointVector accel_;
  JointVector q_;
  ArmTrajectory traj_;
  double traj_start_s_ = 0.0;
  // Webots' motors (ArmCommand::joint_speed): each joint tracks its own target.
  bool tracking_ = false;
  JointVector track_target_ = JointVector::Zero();
  JointVector track_speed_ = JointVector::Zero();
  double finger_speed_m_s_ = 0.0;
  double t_s_ = 0.0;
  Pose2 base_;  // the base's true pose at the last step
  double finger_m_ = 0.0;
  double finger_target_m_ = 0.0;
  bool stalled_ = false;
  bool closing_checked_ = false;  // this closing has been judged
  bool collided_since_open_ = false;
  bool in_contact_ = false;
  int collisions_ = 0;
  std::string last_link_;
  std::vector<BlockFate> fates_;
  std::vector<Eigen::Vector3d> centers_;  // world, for blocks not held
  int held_ = -1;
  Eigen::Vector3d held_offset_ = Eigen::Vector3d::Zero();  // in the grasp frame
  std::vector<GraspOutcome> outcomes_;
  // touching()'s capsules in base_link for (caps_q_, caps_finger_m_).
  bool caps_valid_ = false;
  JointVector caps_q_ = JointVector::Zero();
  double caps_finger_m_ = 0.0;
  std::vector<Capsule> base_caps_;
  // Per-step scratch (kept to avoid allocations): solids near the base, capsules in the world,
  // solids within the capsules' bounds.
  std::vector<int> near_solids_;
  std::vector<Capsule> world_caps_;
  std::vector<int> touched_solids_;
};

}  // namespace ab
