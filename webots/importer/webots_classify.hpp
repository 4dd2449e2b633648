// What the importer does with the objects it found once the whole tree is read: yellow cubes
// become target blocks (or unreachable ones, with the reason), other objects standing on the
// floor become obstacles and the rest distractor items; then the floor is settled (spanning
// everything when the world has no Floor) and the robot's start checked against it.
#pragma once

#include <string>
#include <vector>

#include "webots/importer/webots_extent.hpp"
#include "webots/importer/webots_import.hpp"

namespace ab {

// Slack for "stands on a board", "stands on the floor" and "inside the unit's footprint".
inline constexpr double kBoardTolerance_m = 0.02;
inline constexpr double kFootprintTolerance_m = 0.01;
// A yellow Solid larger than this is not a pickable block (a yellow wall or crate).
inline constexpr double kMaxTargetSize_m = 0.2;

// One store object found in the world: its world extent, colour and name.
struct FoundObject {
  Extent extent;
  Vec3 color{};
  std::string name;
};

// A box on the floor from an extent: its exact footprint when it has one, else world axes.
BoxObstacle obstacle(const std::string& name, const Extent& e);

// Sorts `objects` into out.world.blocks, out.unreachable, out.world.tables and out.world.items.
void classifyObjects(const std::vector<FoundObject>& objects, WebotsImport& out);

// The robot must stand on the floor. Without a Floor node (`floors` = 0) the floor spans
// everything imported (1 m around it); without a robot the episode starts at the floor's
// centre. Throws InputError(source, robot_line, robot type) when the robot is off the floor.
void settleFloorAndStart(WebotsImport& out, int floors, const std::string& source, int robot_line);

}  // namespace ab
