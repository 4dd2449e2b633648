// The one place where the robot's knowledge is made from the simulator's scenario: the store
// plan without blocks or items, the robot's believed model, its given start pose, the mission
// and the built-in components' settings (core/robot/robot_knowledge.hpp).
#pragma once

#include "core/robot/robot_knowledge.hpp"
#include "core/scenario/scenario.hpp"

namespace ab {

// The store plan a robot is given: walls, shelves and tables, never the blocks or items.
StorePlan storePlan(const World& world);

// What the robot knows of `scenario`. Its start is the scenario's nominal start, without the
// episode's start jitter: a robot put down a little off its mark does not know by how much.
RobotKnowledge robotKnowledge(const Scenario& scenario);

}  // namespace ab
