// The documented defaults of an isolated batch's limits (README, `run --help`):
//  - the wall-clock limit of an episode: 60 s plus sim.max_time_s at a floor speed of 1
//    simulated second per wall second (real time), far slower than any episode of the built-in
//    stack runs (hundreds of times real time), so only a hung or crawling component meets it;
//  - the memory of a worker: 80 % of the machine's physical memory shared among the workers,
//    at least 512 MiB.
#pragma once

#include <cstdint>

#include "sim/scenario/scenario.hpp"

namespace ab {

inline constexpr double kFloorSpeed = 1.0;  // simulated s per wall s
inline constexpr double kEpisodeSetupAllowance_s = 60.0;

double defaultEpisodeWallLimit_s(const Scenario& scenario);

std::uint64_t physicalMemoryBytes();
std::uint64_t defaultWorkerMemoryBytes(int workers);

}  // namespace ab
