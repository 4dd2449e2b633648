// The scenario digest: a hash of the task being measured, so compare and check can tell whether
// two result files measured the same thing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace ab {

// 64-bit FNV-1a (offset 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ull);

// Canonical "key=value" lines of the task: seed and every world, mission, sim, score and
// randomize key except the robot parameter draws (those are robot settings).
std::string taskText(const Scenario& scenario);

// 16 hex digits of FNV-1a over the distinct task texts of the configurations, in order.
std::string scenarioDigest(const std::vector<Scenario>& configs);

}  // namespace ab
