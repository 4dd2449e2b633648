// The scenario digest: a hash of the task being measured, so compare and check can tell whether
// two result files measured the same thing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "robot/rng/random_streams.hpp"  // fnv1a64
#include "sim/scenario/scenario.hpp"

namespace ab {

// Canonical "key=value" lines of the task: seed and every world, mission, sim, score and
// randomize key except the robot parameter draws (those are robot settings).
std::string taskText(const Scenario& scenario);

// 16 hex digits of FNV-1a over the distinct task texts of the configurations, in order.
std::string scenarioDigest(const std::vector<Scenario>& configs);

}  // namespace ab
