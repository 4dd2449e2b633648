// Which target blocks the TIAGo can grasp at all, judged on the true store: for each block, a
// base pose in free space beside its shelf, an IK solution within the URDF's joint limits
// (torso lift included) for a horizontal grasp into the shelf, and an arm clear of every board,
// panel, table and wall at the grasp and along the straight approach to it. It reads the
// simulator's truth, so it lives on the batch side (the robot never sees it).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "robot/arm/arm_kinematics.hpp"
#include "robot/geom/pose2.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/world.hpp"

namespace ab {

struct ReachOptions {
  double footprint_radius_m = 0.272;  // the base's bumper disc must touch nothing
  double board_thickness_m = 0.02;    // the shelves' slabs, as the simulated arm sees them
  double finger_open_m = 0.045;       // the gripper open around the block (per finger)
  double approach_m = 0.25;           // the straight approach checked behind the grasp point
  int approach_steps = 5;             // IK points on that approach (each collision-checked)
  int ik_restarts = 2;                // random IK restarts per base pose
  // The base poses tried: the bumper from clearance_min_m to clearance_max_m off the shelf
  // front in clearance_step_m steps, the base centre up to along_max_m either side of the block
  // along the front in along_step_m steps, and five headings (shelf on the left, on the right,
  // facing the shelf and the two diagonals between).
  double clearance_min_m = 0.02;
  double clearance_max_m = 0.62;
  double clearance_step_m = 0.1;
  double along_max_m = 0.6;
  double along_step_m = 0.15;
};

// The scenario's robot: its footprint, the simulated boards, the open gripper and the straight
// approach its grasp machine takes (arm.pre_grasp_offset_m, arm.approach_steps).
ReachOptions reachOptions(const Scenario& scenario);

enum class ReachVerdict { Reachable, NotOnShelf, NoBasePose, OutOfReach, Collision };

struct BlockReach {
  ReachVerdict verdict = ReachVerdict::OutOfReach;
  std::string shelf;          // the unit holding the block ("" when none)
  double depth_m = 0.0;       // behind the unit's front face
  std::string reason;         // "reachable" or why not: the limiting joints or the colliding part
  std::optional<Pose2> base;  // a base pose that works (reachable only)
  JointVector q = JointVector::Zero();  // the grasp configuration there
  int poses_free = 0;                   // base poses tried that were in free space
  int poses_ik = 0;                     // of those, poses with an IK solution for the grasp
};

// One verdict per block, in world.blocks order. Depends only on its arguments (the IK restarts
// are seeded from the block's and the pose's index).
std::vector<BlockReach> analyseReach(const World& world, const ArmModel& model,
                                     const ReachOptions& options = {});

int countReachable(const std::vector<BlockReach>& reach);

// Every input of analyseReach() as text (numbers in hexadecimal floating point): equal keys,
// equal verdicts, so a worker may reuse the last count (WorkerResources::reachable).
std::string reachKey(const World& world, const ReachOptions& options);

}  // namespace ab
