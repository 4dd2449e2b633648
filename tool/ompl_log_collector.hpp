// `aislebench run --ompl-log FILE`: every plan the batch's episodes make, as runs of OMPL's
// benchmark log (ompl_benchmark_statistics.py / Planner Arena read it), in row order whatever
// the worker count.
#pragma once

#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "sim/episode/episode.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab::cli {

class OmplLogCollector {
 public:
  // Called from worker threads with each finished episode's trace.
  void add(const EpisodeRow& row, const EpisodeTrace& trace);
  // Planners are labelled by their OMPL class, with the configuration index when the scenario
  // has several (a matrix over planners or smoothers).
  void write(const std::string& path, const ScenarioSet& set) const;

 private:
  struct Run {
    int config, episode, plan;
    OmplRun run;
  };
  mutable std::mutex mutex_;
  std::vector<Run> runs_;
};

}  // namespace ab::cli
