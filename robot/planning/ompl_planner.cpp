// One seeded, budgeted OMPL plan; see ompl_planner.hpp.
#include "robot/planning/ompl_planner.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

#include "robot/api/input_error.hpp"
#include "robot/planning/ompl_setup.hpp"
#include "robot/planning/seeded_ompl.hpp"

namespace ab {
namespace ob = ompl::base;

namespace {

Eigen::Vector2d position(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

std::vector<std::array<Eigen::Vector2d, 2>> graphEdges(const ob::Planner& planner) {
  ob::PlannerData data(planner.getSpaceInformation());
  planner.getPlannerData(data);
  std::vector<std::array<Eigen::Vector2d, 2>> edges;
  std::vector<unsigned int> out;
  for (unsigned int v = 0; v < data.numVertices(); ++v) {
    data.getEdges(v, out);
    const Eigen::Vector2d a = position(data.getVertex(v).getState());
    for (unsigned int w : out) edges.push_back({a, position(data.getVertex(w).getState())});
  }
  return edges;
}

// The planner section the stack hands on as settings (its defaults when made without them),
// with the context's budget.
PlannerParams settingsOf(const PlannerContext& context) {
  PlannerParams p = context.params.settingsOrDefaults<PlannerParams>();
  p.max_iterations = context.budget.max_iterations;
  p.max_collision_checks = context.budget.max_collision_checks;
  return p;
}

}  // namespace

OmplPlanner::OmplPlanner(const PlannerInfo& info, const PlannerContext& context)
    : info_(info), cspace_(context.cspace), params_(settingsOf(context)) {
  if (!info.deterministic) throw InputError("", 0, "planner.name", std::string(info.note));
}

PlanAttempt OmplPlanner::plan(const PlanQuery& query) {
  const PlanSeeds seeds = derivePlanSeeds(query.seed);
  CheckCounters counters;
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(cspace_, seeds.samplers, counters);
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  setPosition(start.get(), query.start_m);
  setPosition(goal.get(), query.goal_m);
  problem->setStartAndGoalStates(start, goal);
  problem->setOptimizationObjective(std::make_shared<SeededPathLength>(si));

  const ob::PlannerPtr planner = makeSeededPlanner(info_, si, params_, seeds.planner);
  planner->setProblemDefinition(problem);
  planner->setup();
  // The budget counts work: one evaluation per planner loop iteration, plus the checks made.
  const auto max_iterations = static_cast<std::uint64_t>(params_.max_iterations);
  const auto max_checks = static_cast<std::uint64_t>(params_.max_collision_checks);
  std::uint64_t evaluations = 0;
  const ob::PlannerTerminationCondition budget([&] {
    ++evaluations;
    return evaluations > max_iterations || counters.total() >= max_checks;
  });
  const ob::PlannerStatus status = planner->solve(budget);
  PlanAttempt a;
  a.status = status.asString();
  a.status_code = static_cast<int>(ob::PlannerStatus::StatusType(status));
  a.iterations = evaluations;
  a.collision_checks = counters.total();
  a.solved = problem->hasExactSolution();
  if (a.solved)
    a.path_m = toPoints(*problem->getSolutionPath()->as<ompl::geometric::PathGeometric>());
  if (query.collect_graph) a.graph_edges_m = graphEdges(*planner);
  return a;
}

}  // namespace ab
