// One episode's result as it becomes one CSV row.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ab {

// ok: the mission ended by itself; timeout: the watchdog (sim.max_time_s) ended it;
// error: an exception or a non-finite state ended it (message says which).
enum class EpisodeStatus { Ok, Timeout, Error };

std::string_view statusName(EpisodeStatus status);

struct EpisodeRow {
  int config = 0;
  int episode = 0;
  std::uint64_t seed = 0;
  EpisodeStatus status = EpisodeStatus::Ok;
  std::string message;
  std::vector<double> metrics;  // indexed like metricRegistry(); NaN = not measured (empty cell)
};

}  // namespace ab
