// Webots world -> aislebench World: the store-relevant nodes of a parsed .wbt (Wall, Cabinet,
// Table, Floor, Solid/Shape boxes, nested Transform/Pose/Group, the robot's pose) in the world
// frame, with unreachable targets set apart and the unknown node types counted.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/geom/pose2.hpp"
#include "core/scenario/world.hpp"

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
  std::vector<UnreachableBlock> unreachable;
  std::map<std::string, int> skipped;  // node types the importer does not model -> count
  std::size_t nodes = 0;               // nodes in the file
  std::size_t externprotos = 0;
};

// A yellow box (target block): PBR baseColor (or Material diffuseColor) with red and green
// >= 0.8 and blue <= 0.3; the seed's honey jars (green 0.72..0.78) fail it on purpose.
bool isTargetYellow(const Vec3& rgb);

// Highest board a target may stand on and still be picked (TIAGo with the torso lifted).
inline constexpr double kMaxReachableBoard_m = 1.4;

// Parses and converts. Throws InputError(source, line, field, ...) on syntax errors and bad
// values (a non-finite number, a size that is not positive, a rotation axis of length zero).
WebotsImport importWebotsWorld(std::string_view text, const std::string& source);

}  // namespace ab
