// Shared fixtures for the batch tests: a small synthetic scenario set (two swept keys) and a
// deterministic episode function whose run time varies, so completion order varies with -j.
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "batch/runner/batch_runner.hpp"
#include "robot/rng/rng.hpp"
#include "sim/score/metrics.hpp"

namespace ab::test {

// configs = planners x speeds (2 x 3 = 6 configs), `episodes` each.
inline ScenarioSet syntheticSet(int episodes) {
  ScenarioSet set;
  set.source = "synthetic.yaml";
  set.digest = "0123abcd";
  set.swept_keys = {"planner.name", "control.max_speed"};
  for (const char* planner : {"rrt", "rrt,star"})
    for (const char* speed : {"0.5", "1", "1.5"}) {
      Scenario s;
      s.name = "synthetic";
      s.seed = 42;
      s.episodes = episodes;
      s.swept = {{"planner.name", planner}, {"control.max_speed", speed}};
      set.configs.push_back(s);
    }
  return set;
}

// Metrics from the episode's own generator; some NaN and inf cells; odd amounts of work.
inline EpisodeOutput syntheticEpisode(const Scenario& scenario, int config, int episode,
                                      bool keep_trace, WorkerResources* = nullptr) {
  EpisodeOutput out;
  out.row.config = config;
  out.row.episode = episode;
  out.row.seed = deriveEpisodeSeed(scenario.seed, static_cast<std::uint64_t>(config),
                                   static_cast<std::uint64_t>(episode));
  Rng rng(out.row.seed, Stream::Stack);
  const int work = 1000 + static_cast<int>(rng.below(40000));
  double acc = 0.0;
  for (int i = 0; i < work; ++i) acc += rng.normal();
  for (std::size_t i = 0; i < metricRegistry().size(); ++i)
    out.row.metrics.push_back(acc * 0.01 * static_cast<double>(i + 1));
  out.row.metrics[0] = static_cast<double>(10 + episode);  // sim_time_s
  if (episode % 5 == 2) out.row.metrics[1] = std::numeric_limits<double>::quiet_NaN();
  if (episode % 7 == 3) out.row.metrics[2] = std::numeric_limits<double>::infinity();
  if (episode % 4 == 1) out.row.message = "note, with \"quotes\"";
  if (keep_trace) {
    out.trace.truth.push_back({0.0, {0.0, 0.0, 0.0}});
    out.trace.odometry.push_back({0.0, {0.0, 0.0, 0.0}});
    out.trace.events.push_back("0.000 start");
  }
  return out;
}

}  // namespace ab::test
