// One seeded, budgeted OMPL plan plus smoothing and the exact reference (see plan.hpp).
#include "core/planning/plan.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

#include "core/planning/cspace.hpp"
#include "core/planning/ompl_setup.hpp"
#include "core/planning/planner_registry.hpp"
#include "core/planning/seeded_ompl.hpp"
#include "core/planning/smoothing.hpp"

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

}  // namespace

PlanResult planPath(const VisibilityGraph& space, const PlannerParams& params,
                    const PlanRequest& request) {
  const PlannerInfo& info = findPlanner(params.name);
  const BinaryGrid& cspace = space.cspace();
  const PlanSeeds seeds = derivePlanSeeds(request.seed);
  PlanResult result;
  result.optimal = space.shortestPath(request.start_m, request.goal_m);

  CheckCounters counters;
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(cspace, seeds.samplers, counters);
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  setPosition(start.get(), request.start_m);
  setPosition(goal.get(), request.goal_m);
  problem->setStartAndGoalStates(start, goal);
  problem->setOptimizationObjective(std::make_shared<SeededPathLength>(si));

  const ob::PlannerPtr planner = makeSeededPlanner(info, si, params, seeds.planner);
  planner->setProblemDefinition(problem);
  planner->setup();
  // The budget counts work: one evaluation per planner loop iteration, plus the checks made.
  const auto max_iterations = static_cast<std::uint64_t>(params.max_iterations);
  const auto max_checks = static_cast<std::uint64_t>(params.max_collision_checks);
  std::uint64_t evaluations = 0;
  const ob::PlannerTerminationCondition budget([&] {
    ++evaluations;
    return evaluations > max_iterations || counters.total() >= max_checks;
  });
  const ob::PlannerStatus status = planner->solve(budget);
  result.status = status.asString();
  result.status_code = static_cast<int>(ob::PlannerStatus::StatusType(status));
  result.iterations = evaluations;
  result.collision_checks = counters.total();
  result.solved = problem->hasExactSolution();
  if (result.solved) {
    const auto* path = problem->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    result.raw_path_m = toPoints(*path);
  }
  if (request.collect_graph) result.graph_edges_m = graphEdges(*planner);

  CheckCounters smoothing;
  result.smoothed_path_m =
      smoothPath(cspace, result.raw_path_m, params.smoother, params, seeds.simplifier, smoothing);
  result.smoothing_checks = smoothing.total();
  return result;
}

}  // namespace ab
