// Collects plans into OMPL's benchmark log; see ompl_log_collector.hpp.
#include "tool/ompl_log_collector.hpp"

#include <algorithm>

#include "robot/planning/planner_registry.hpp"

namespace ab::cli {

void OmplLogCollector::add(const EpisodeRow& row, const EpisodeTrace& trace) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t k = 0; k < trace.plans.size(); ++k)
    runs_.push_back({row.config, row.episode, static_cast<int>(k), trace.plans[k].ompl});
}

void OmplLogCollector::write(const std::string& path, const ScenarioSet& set) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Run> runs = runs_;
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) {
    return std::tie(a.config, a.episode, a.plan) < std::tie(b.config, b.episode, b.plan);
  });
  const Scenario& first = set.configs.front();
  OmplBenchmarkLog log("aislebench " + first.name);
  log.setExperimentProperty("max iterations INTEGER", std::to_string(first.planner.max_iterations));
  log.setExperimentProperty("max collision checks INTEGER",
                            std::to_string(first.planner.max_collision_checks));
  for (const Run& r : runs) {
    const Scenario& s = set.configs[static_cast<std::size_t>(r.config)];
    // OMPL's class name for its planners; a planner of another kind by its registered name.
    std::string label = s.planner.name;
    for (const PlannerInfo& info : plannerRegistry())
      if (info.name == s.planner.name) label = info.ompl_name;
    if (set.configs.size() > 1) label += " config " + std::to_string(r.config);
    log.addRun(label, r.run);
  }
  log.write(path);
}

}  // namespace ab::cli
