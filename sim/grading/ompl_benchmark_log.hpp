// Planner runs in OMPL's benchmark log format (ompl::tools::Benchmark::saveResultsToStream,
// OMPL 1.5.2), the text that ompl_benchmark_statistics.py turns into a database for Planner
// Arena. Runs are collected per planner; the file is written deterministically (no host name,
// date or wall time unless the caller adds them as properties).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "robot/planning/plan.hpp"
#include "sim/score/path_quality.hpp"

namespace ab {

// One run: property "name TYPE" (TYPE = BOOLEAN | INTEGER | REAL | ENUM) → value text.
using OmplRun = std::map<std::string, std::string>;

// The standard properties of one plan: status ENUM, solved BOOLEAN, approximate solution,
// solution length/segments/clearance, simplified solution length/segments/clearance,
// iterations INTEGER, collision checks INTEGER, graph motions INTEGER (when collected), plus
// aislebench's path ratio REAL and optimal length REAL. Unsolved runs leave path values empty.
OmplRun omplRun(const PlanResult& plan, const PathQuality& raw, const PathQuality& smoothed);

class OmplBenchmarkLog {
 public:
  explicit OmplBenchmarkLog(std::string experiment) : experiment_(std::move(experiment)) {}

  // An experiment property, e.g. ("max iterations INTEGER", "20000").
  void setExperimentProperty(const std::string& name_and_type, const std::string& value);
  // A planner's common setting, e.g. ("goal_bias", "0.05"); shown per planner configuration.
  void setPlannerSetting(const std::string& planner, const std::string& name,
                         const std::string& value);
  // Runs keep the order they are added in (add them in episode order for a stable file).
  void addRun(const std::string& planner, OmplRun run);

  std::string text() const;
  // Throws std::runtime_error when the file cannot be written.
  void write(const std::string& path) const;

 private:
  struct Planner {
    std::string name;
    std::map<std::string, std::string> settings;
    std::vector<OmplRun> runs;
  };
  Planner& planner(const std::string& name);

  std::string experiment_;
  std::vector<std::pair<std::string, std::string>> properties_;
  std::vector<Planner> planners_;  // in first-seen order
};

}  // namespace ab
