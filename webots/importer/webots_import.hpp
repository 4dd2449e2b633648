// Webots world -> aislebench World: the store-relevant nodes of a parsed .wbt (Wall, Cabinet,
// Table, Floor, every Solid with a boundingObject of Box/Cylinder/Sphere/Capsule primitives,
// visible Box shapes of Solids without one, the object PROTOs of webots_objects.hpp, nested
// Transform/Pose/Group, DEF/USE, the robot's pose and devices) in the world frame, with
// unreachable targets set apart and what was skipped counted by type.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "robot/geom/pose2.hpp"
#include "sim/scenario/world.hpp"
#include "webots/importer/webots_robot_devices.hpp"

namespace ab {

struct UnreachableBlock {
  Block block;
  std::string reason;  // "outside the walls" / "not on a shelf board ..."
};

struct WebotsImport {
  std::string header;  // "#VRML_SIM R2023a utf8"
  World world;         // blocks: the reachable targets only
  bool has_robot = false;
  std::string robot_type;  // e.g. "TiagoSteel"
  Pose2 robot_start;
  // The robot node's controller field (the folder name under PROJECT/controllers), name (its
  // PROTO's default when the file leaves it out, "" for a PROTO the importer does not know) and
  // customData, and where the node stands in the file (for errors).
  std::string robot_controller;
  std::string robot_name;
  std::string robot_custom_data;
  bool robot_supervisor = false;
  int robot_line = 0;
  WebotsRobotDevices robot_devices;  // the robot's camera, display, lidar, compass, GPS ...
  std::vector<UnreachableBlock> unreachable;
  // What was not imported, by type: node types the importer does not model, geometry it cannot
  // bound ("Mesh (in a boundingObject)", "IndexedFaceSet (visible shape of a Solid without
  // boundingObject)"), "Cabinet (tilted)" -> count.
  std::map<std::string, int> skipped;
  std::size_t nodes = 0;  // nodes in the file
  std::size_t externprotos = 0;
};

// Targets are the yellow Solids no larger than 0.2 m: colour (baseColor, diffuseColor) within
// kYellowTolerance of (1, 1, 0), i.e. red and green >= 0.8 and blue <= 0.3. Honey jars
// (0.839, 0.573, 0.106) and green cubes fail it and become distractors.
inline constexpr Vec3 kYellowTolerance{0.2, 0.2, 0.3};
bool isTargetYellow(const Vec3& rgb);

// Highest board a target may stand on and still be picked (TIAGo with the torso lifted).
inline constexpr double kMaxReachableBoard_m = 1.4;

// Parses and converts. Throws InputError(source, line, field, ...) on syntax errors and bad
// values (a non-finite number, a size that is not positive, a rotation axis of length zero).
WebotsImport importWebotsWorld(std::string_view text, const std::string& source);

}  // namespace ab
