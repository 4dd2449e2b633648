// 3D collision geometry of the arm against the store: arm links as capsules (segments with a
// radius) and the shelves' boards and panels, tables and walls as oriented solid boxes, all in
// the world frame given the base's true pose.
#pragma once

#include <optional>
#include <vector>

#include "robot/api/store_plan.hpp"
#include "robot/arm/arm_kinematics.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

struct Capsule {
  Eigen::Vector3d a_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  const char* link = "";  // which part of the arm, for traces and tests
};

// A solid box: centre pose in the world and half extents along its own axes.
struct SolidBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_m = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d bounds;  // world-axis bounding box, for the quick reject
};

SolidBox makeSolidBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_m);

// Distance from the segment a–b to the box (0 when they touch or overlap). Method: in the box
// frame the distance of the point a + t(b − a) to the box, Eigen's
// AlignedBox::exteriorDistance, is convex in t (distance to a convex set composed with an
// affine map), so a golden-section search over t ∈ [0, 1] finds its minimum; it stops when the
// bracket is below 1e-9 of the segment (about 45 evaluations), plus both end points.
double segmentBoxDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const SolidBox& box);
// True when the capsule and the box overlap (segment–box distance below the radius).
bool overlaps(const Capsule& c, const SolidBox& box);

// The shelf unit's solid parts: one slab per board (top surface at the board height, given
// thickness), the top slab (upper surface at height_m), the back panel (on the side opposite
// front_yaw_rad) and the two end panels; the front and the space between boards are open.
std::vector<SolidBox> shelfSolids(const ShelfUnit& unit, double thickness_m);
// Every solid the arm can hit: all shelf units' parts, tables and walls (from the floor up).
std::vector<SolidBox> worldSolids(const StorePlan& world, double board_thickness_m);

// base_link in the world: the planar pose lifted to the wheel-axle height.
Eigen::Isometry3d baseInWorld(const ArmModel& model, const Pose2& base);

// The arm as capsules in the frame `base` maps base_link to: upper arm, elbow, forearm, wrist
// (radii from the URDF's link cylinders), the gripper body (radius 0.03 m, from the front
// frame 0.099 m along the approach) and the two finger plates (radius 0.02 m, along the finger
// length, at their opening `finger_m`).
std::vector<Capsule> armCapsules(const ArmModel& model, const ArmFrames& frames, double finger_m,
                                 const Eigen::Isometry3d& base);

struct CollisionHit {
  int capsule = -1;
  int solid = -1;
};
std::optional<CollisionHit> firstCollision(const std::vector<Capsule>& capsules,
                                           const std::vector<SolidBox>& solids);

}  // namespace ab
