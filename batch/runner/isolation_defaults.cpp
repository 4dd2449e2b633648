// The isolated batch's default limits; see isolation_defaults.hpp.
#include "batch/runner/isolation_defaults.hpp"

#include <unistd.h>

#include <algorithm>

namespace ab {

double defaultEpisodeWallLimit_s(const Scenario& scenario) {
  return kEpisodeSetupAllowance_s + scenario.sim.max_time_s / kFloorSpeed;
}

std::uint64_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0
             ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
             : 0;
}

std::uint64_t defaultWorkerMemoryBytes(int workers) {
  const std::uint64_t floor = std::uint64_t{512} << 20;
  const std::uint64_t share =
      physicalMemoryBytes() / 10 * 8 / static_cast<std::uint64_t>(std::max(1, workers));
  return std::max(floor, share);
}

}  // namespace ab
