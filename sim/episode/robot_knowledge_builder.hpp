// The one place where the robot's knowledge is made from the simulator's scenario: the store
// plan without blocks or items, the robot's believed model, its given start pose and the
// mission (robot/api/robot_knowledge.hpp); and the built-in stack's settings, which the
// episode hands the program through its parameters (robot/stack/stack_settings.hpp).
#pragma once

#include <memory>

#include "robot/api/component_params.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/stack/stack_settings.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// The store plan a robot is given: walls, shelves and tables, never the blocks or items.
StorePlan storePlan(const World& world);

// What the robot knows of `scenario`. Its start is the scenario's nominal start, without the
// episode's start jitter: a robot put down a little off its mark does not know by how much.
RobotKnowledge robotKnowledge(const Scenario& scenario);

// The scenario's sections control, mapping, localization, exploration, planner, perception and
// arm: how the built-in stack is tuned.
StackSettings stackSettings(const Scenario& scenario);

// The parameters the scenario's program is made with: program.params and `settings` (the
// scenario's stackSettings, shared) as settings. Every program gets them: the built-in one reads
// them, and a program that makes the built-in program or its parts hands them on.
ComponentParams programParams(const Scenario& scenario,
                              std::shared_ptr<const StackSettings> settings);

}  // namespace ab
