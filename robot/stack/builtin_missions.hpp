// The built-in missions, registered in Components::missions the way a plugin registers its own:
// the reference project's waypoint route, UMBmark's squares, the autonomous pick mission and
// the planner-only plan queries.
#pragma once

#include <vector>

#include "robot/api/components.hpp"

namespace ab {

void addBuiltinMissions(MissionTable& table);

// The mission section's waypoints (odometry frame) as a route: grasp waypoints (action ≥ 0) and
// waypoints with a heading are stops.
std::vector<RoutePoint> waypointRoute(const MissionParams& mission);

// One UMBmark run: the L × L square from the origin facing +x, clockwise = right turns.
std::vector<RoutePoint> squareRoute(double side_m, bool clockwise);

}  // namespace ab
