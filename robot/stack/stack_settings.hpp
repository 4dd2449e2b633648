// The built-in stack's tuning, the scenario's sections control, mapping, localization,
// exploration, planner, perception and arm: not what the robot knows (RobotKnowledge) but how the
// built-in robot software is set up. The episode puts them into the program's parameters as
// settings (ComponentParams::settings<StackSettings>()); the built-in program reads them there
// and hands each part it makes its own section the same way (the controller its ControlParams,
// the planner its PlannerParams, the detector its PerceptionParams, the localiser its
// LocalizationParams and MappingParams).
#pragma once

#include "robot/arm/arm_params.hpp"
#include "robot/mapping/mapping_params.hpp"
#include "robot/perception/perception_params.hpp"
#include "robot/planning/planner_params.hpp"
#include "robot/stack/control_params.hpp"

namespace ab {

struct StackSettings {
  ControlParams control;
  MappingParams mapping;
  LocalizationParams localization;
  ExplorationParams exploration;
  PlannerParams planner;
  PerceptionParams perception;
  ArmParams arm;
};

}  // namespace ab
