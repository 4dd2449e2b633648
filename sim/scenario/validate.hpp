// Checks that involve more than one key (step multiples, lidar mask inside the rays, boards
// inside their shelf, enough slots for the blocks), made after a configuration is parsed.
#pragma once

#include <optional>
#include <string>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/yaml_reader.hpp"

namespace ab {

struct Problem {
  std::string key;
  std::string message;
};

// The robot's own consistency; also used after per-episode draws.
std::optional<Problem> robotProblem(const RobotParams& robot);

// Throws InputError at the line where the offending key was written.
void validateScenario(const Scenario& s, const ParseState& state);

// Checks each component name against s.components (an unknown name lists the registered ones)
// and its parameters against the component's schema, then fills in the defaults. Throws
// InputError at the offending key's line.
void resolveComponents(Scenario& s, const ParseState& state);

// The side of the cubes a randomised layout places: the world's blocks', else the default.
double layoutBlockSize(const World& world);

}  // namespace ab
