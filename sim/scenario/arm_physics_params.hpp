// The simulator's side of the arm (arm.physics.*): the rules the true world applies to a grasp,
// the shelf board geometry the arm collides with, joint accelerations and the basket. The
// robot's software never sees these (robot/arm/arm_params.hpp holds what it knows).
#pragma once

#include <array>

namespace ab {

// Simulator side: the rules the true world applies to a grasp (sim/world/arm_sim.hpp).
struct ArmPhysicsParams {
  // The grasp rule (sim/world/arm_sim.hpp): the block centre may be this far from the grasp
  // point along the finger plates' width, and the block must overlap the finger plates' length
  // by at least min_finger_contact_m (a fingertip pinch counts, as in the reference project's
  // grasps).
  double grasp_tolerance_m = 0.02;
  double min_finger_contact_m = 0.01;
  double board_thickness_m = 0.02;   // shelf boards, top, back and side panels (slabs)
  double accel_time_s = 0.5;         // each joint reaches its URDF velocity limit in this time
  double collision_step_rad = 0.01;  // max joint change between two collision checks
  // The basket on the robot, in base_link: under the reference project's basket preset's grasp
  // point.
  std::array<double, 2> basket_center_m{0.32, -0.08};
  double basket_half_size_m = 0.12;  // square footprint
  double basket_bottom_z_m = 0.30;
  double basket_rim_z_m = 0.60;
};

}  // namespace ab
