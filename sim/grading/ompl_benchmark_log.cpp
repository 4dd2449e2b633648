// The OMPL benchmark log writer (see ompl_benchmark_log.hpp). Layout follows OMPL 1.5.2's
// Benchmark::saveResultsToStream line for line, since the statistics script parses by position.
#include "sim/grading/ompl_benchmark_log.hpp"

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace ab {
namespace {

std::string real(double x) {
  if (!std::isfinite(x)) return "";  // the script stores empty fields as NULL
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

}  // namespace

OmplRun omplRun(const PlanResult& plan, const PathQuality& raw, const PathQuality& smoothed) {
  OmplRun run;
  run["status ENUM"] = std::to_string(plan.status_code);
  run["solved BOOLEAN"] = plan.solved ? "1" : "0";
  run["approximate solution BOOLEAN"] =
      plan.status_code == static_cast<int>(ompl::base::PlannerStatus::APPROXIMATE_SOLUTION) ? "1"
                                                                                            : "0";
  run["iterations INTEGER"] = std::to_string(plan.iterations);
  run["collision checks INTEGER"] = std::to_string(plan.collision_checks);
  if (!plan.graph_edges_m.empty())
    run["graph motions INTEGER"] = std::to_string(plan.graph_edges_m.size());
  run["optimal length REAL"] = plan.optimal.found ? real(plan.optimal.length_m) : "";
  if (plan.solved) {
    run["solution length REAL"] = real(raw.length_m);
    run["solution segments INTEGER"] = std::to_string(raw.segments);
    run["solution clearance REAL"] = real(raw.min_clearance_m);
    run["solution path ratio REAL"] = real(raw.ratio);
    run["simplified solution length REAL"] = real(smoothed.length_m);
    run["simplified solution segments INTEGER"] = std::to_string(smoothed.segments);
    run["simplified solution clearance REAL"] = real(smoothed.min_clearance_m);
    run["simplified solution path ratio REAL"] = real(smoothed.ratio);
  }
  return run;
}

OmplBenchmarkLog::Planner& OmplBenchmarkLog::planner(const std::string& name) {
  for (Planner& p : planners_)
    if (p.name == name) return p;
  planners_.push_back({name, {}, {}});
  return planners_.back();
}

void OmplBenchmarkLog::setExperimentProperty(const std::string& name_and_type,
                                             const std::string& value) {
  properties_.emplace_back(name_and_type, value);
}

void OmplBenchmarkLog::setPlannerSetting(const std::string& planner_name, const std::string& name,
                                         const std::string& value) {
  planner(planner_name).settings[name] = value;
}

void OmplBenchmarkLog::addRun(const std::string& planner_name, OmplRun run) {
  planner(planner_name).runs.push_back(std::move(run));
}

std::string OmplBenchmarkLog::text() const {
  std::ostringstream out;
  std::size_t run_count = 0;
  for (const Planner& p : planners_) run_count = std::max(run_count, p.runs.size());
  // Debian's ompl/config.h leaves OMPL_VERSION empty; the numeric parts are set.
  out << "OMPL version " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.'
      << OMPL_PATCH_VERSION << "\n";
  out << "Experiment " << (experiment_.empty() ? "NO_NAME" : experiment_) << "\n";
  out << properties_.size() << " experiment properties\n";
  for (const auto& [name, value] : properties_) out << name << " = " << value << "\n";
  // Host, date and timing are not recorded: the export is reproducible byte for byte.
  out << "Running on aislebench\n";
  out << "Starting at unrecorded\n";
  out << "<<<|\naislebench: budgets in iterations and collision checks, not seconds\n|>>>\n";
  out << "<<<|\n|>>>\n";
  out << "0 is the random seed\n";
  out << "0 seconds per run\n";
  out << "0 MB per run\n";
  out << run_count << " runs per planner\n";
  out << "0 seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status";
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
    out << '|'
        << ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
               .asString();
  out << "\n";
  out << planners_.size() << " planners\n";
  for (const Planner& p : planners_) {
    out << p.name << "\n";
    out << p.settings.size() << " common properties\n";
    for (const auto& [name, value] : p.settings) out << name << " = " << value << "\n";
    std::set<std::string> names;  // sorted, as OMPL prints them
    for (const OmplRun& run : p.runs)
      for (const auto& entry : run) names.insert(entry.first);
    out << names.size() << " properties for each run\n";
    for (const std::string& name : names) out << name << "\n";
    out << p.runs.size() << " runs\n";
    for (const OmplRun& run : p.runs) {
      for (const std::string& name : names) {
        const auto it = run.find(name);
        if (it != run.end()) out << it->second;
        out << "; ";
      }
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

void OmplBenchmarkLog::write(const std::string& path) const {
  std::ofstream file(path, std::ios::binary);
  file << text();
  if (!file) throw std::runtime_error("cannot write OMPL benchmark log " + path);
}

}  // namespace ab
