// Every registered deterministic planner on hand-made maps: collision-free in the inflated space
// (and so the footprint clears every obstacle cell), never shorter than the exact optimum,
// smoothing keeps validity, and the same seed gives the same path serially and in parallel.
#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <thread>

#include "planning_test_maps.hpp"
#include "robot/api/input_error.hpp"
#include "robot/planning/builtin_smoothers.hpp"
#include "robot/planning/cspace.hpp"
#include "robot/planning/plan.hpp"
#include "robot/planning/planner_registry.hpp"
#include "robot/planning/seeded_ompl.hpp"
#include "robot/planning/smoothing.hpp"
#include "sim/score/path_quality.hpp"

namespace ab {
namespace {

using Eigen::Vector2d;
constexpr double kRadius = 0.3;

bool pathFree(const BinaryGrid& cspace, const std::vector<Vector2d>& path) {
  if (path.size() < 2) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!segmentFreeWorld(cspace, path[i - 1], path[i])) return false;
  return true;
}

PlannerParams params(std::string_view name, std::string_view smoother) {
  PlannerParams p;
  p.name = std::string(name);
  p.smoother = std::string(smoother);
  p.max_iterations = 3000;
  p.fmt_samples = 500;
  return p;
}

struct Case {
  BinaryGrid raw;
  Vector2d start, goal;
};

std::vector<Case> cases() {
  return {{test::twoShelves(), {1.0, 3.0}, {9.0, 3.0}},  // along the middle aisle
          {test::twoShelves(), {5.0, 0.7}, {5.0, 5.3}},  // across both shelves
          {test::uTrap(), {5.0, 4.0}, {5.0, 1.0}}};      // out of the U
}

TEST(PlanningPlanners, ValidAndNeverBelowOptimal) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  for (const Case& c : cases()) {
    const BinaryGrid cspace = inflateGrid(c.raw, c.raw.geometry.resolution_m < 0.2 ? kRadius : 0.0);
    const VisibilityGraph graph(cspace);
    for (const PlannerInfo& info : plannerRegistry()) {
      if (!info.deterministic) continue;
      SCOPED_TRACE(info.name);
      const PlannerParams p = params(info.name, "none");
      const PlanResult r = planPath(graph, p, {c.start, c.goal, 7});
      ASSERT_TRUE(r.optimal.found);
      ASSERT_TRUE(r.solved) << r.status;
      EXPECT_GT(r.iterations, 0u);
      EXPECT_GT(r.collision_checks, 0u);
      EXPECT_EQ(r.raw_path_m.front(), c.start);
      EXPECT_EQ(r.raw_path_m.back(), c.goal);
      EXPECT_EQ(r.smoothed_path_m, r.raw_path_m);  // smoother none
      for (const SmootherTable::Entry& s : builtinSmoothers().entries()) {
        SCOPED_TRACE(s.name);
        const std::vector<Vector2d> smoothed =
            builtinSmoothers()
                .make("path smoother", s.name, {cspace, partParams(p.smoother_params, p)})
                ->smooth(r.raw_path_m, derivePlanSeeds(7).simplifier)
                .path_m;
        EXPECT_TRUE(pathFree(cspace, r.raw_path_m));
        EXPECT_TRUE(pathFree(cspace, smoothed));
        EXPECT_EQ(smoothed.front(), c.start);
        EXPECT_EQ(smoothed.back(), c.goal);
        for (const auto* path : {&r.raw_path_m, &smoothed}) {
          const PathQuality q = pathQuality(*path, r.optimal.length_m, c.raw, 0.02);
          EXPECT_GE(q.ratio, 1.0 - 1e-6);
          EXPECT_FALSE(q.below_optimal);
          if (c.raw.geometry.resolution_m < 0.2) {
            EXPECT_GE(q.min_clearance_m, kRadius - 1e-9);
          }
        }
      }
    }
  }
}

TEST(PlanningPlanners, RefusedAndUnknownPlanners) {
  const VisibilityGraph graph(test::uTrap());
  EXPECT_THROW(planPath(graph, params("prmstar", "none"), {{1, 1}, {9, 9}, 1}), InputError);
  EXPECT_THROW(planPath(graph, params("nosuch", "none"), {{1, 1}, {9, 9}, 1}), InputError);
  EXPECT_THROW(planPath(graph, params("rrtconnect", "nosuch"), {{1, 1}, {9, 9}, 1}), InputError);
  const PlanResult r = planPath(graph, params("rrtconnect", "none"), {{3.25, 3.25}, {9, 9}, 1});
  EXPECT_FALSE(r.solved);  // start inside the U's bar
  EXPECT_FALSE(r.optimal.found);
}

TEST(PlanningPlanners, SameSeedSamePathSeriallyAndInParallel) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const BinaryGrid cspace = inflateGrid(test::twoShelves(), kRadius);
  const VisibilityGraph graph(cspace);
  const std::vector<std::string> names = {"rrt",     "rrtconnect", "rrtstar",     "informedrrtstar",
                                          "bitstar", "fmt",        "lazyprmstar", "rrtsharp"};
  auto run = [&](const std::string& name, std::uint64_t seed) {
    return planPath(graph, params(name, "shortcut"), {{1.0, 3.0}, {5.0, 5.3}, seed});
  };
  std::vector<PlanResult> serial;
  for (const std::string& n : names) serial.push_back(run(n, 42));
  // All planners at once, twice each, on separate threads.
  std::vector<PlanResult> parallel(2 * names.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < parallel.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = run(names[i % names.size()], 42); });
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < parallel.size(); ++i) {
    const PlanResult& a = serial[i % names.size()];
    SCOPED_TRACE(names[i % names.size()]);
    ASSERT_TRUE(a.solved);
    EXPECT_EQ(parallel[i].raw_path_m, a.raw_path_m);
    EXPECT_EQ(parallel[i].smoothed_path_m, a.smoothed_path_m);
    EXPECT_EQ(parallel[i].iterations, a.iterations);
    EXPECT_EQ(parallel[i].collision_checks, a.collision_checks);
  }
  // A different seed gives a different tree (the seed is really used).
  EXPECT_NE(run("rrtconnect", 43).raw_path_m, serial[1].raw_path_m);
}

// The graph comes out of the planners' nearest-neighbour structures in their list() order, which
// follows the GNAT tree's shape: with OMPL's clock-seeded pivots it differs from plan to plan
// even in one process. BIT* prunes in that order, which once moved its collision checks.
TEST(PlanningPlanners, SameSeedSameGraphInTheSameOrder) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const BinaryGrid cspace = inflateGrid(test::twoShelves(), kRadius);
  const VisibilityGraph graph(cspace);
  for (const PlannerInfo& info : plannerRegistry()) {
    if (!info.deterministic) continue;
    SCOPED_TRACE(info.name);
    const PlannerParams p = params(info.name, "none");
    const PlanRequest request{{1.0, 3.0}, {5.0, 5.3}, 42, true};
    const PlanResult a = planPath(graph, p, request);
    const PlanResult b = planPath(graph, p, request);
    // The optimising planners use the whole budget: well past one GNAT leaf (50 states), so
    // their trees have split. RRT and RRTConnect stop at their first solution.
    if (info.asymptotically_optimal) {
      EXPECT_GT(a.graph_edges_m.size(), 100u);
    }
    EXPECT_EQ(a.collision_checks, b.collision_checks);
    ASSERT_EQ(a.graph_edges_m.size(), b.graph_edges_m.size());
    std::size_t first_difference = a.graph_edges_m.size();
    for (std::size_t i = 0;
         i < a.graph_edges_m.size() && first_difference == a.graph_edges_m.size(); ++i)
      if (a.graph_edges_m[i] != b.graph_edges_m[i]) first_difference = i;
    EXPECT_EQ(first_difference, a.graph_edges_m.size())
        << "edges differ from index " << first_difference;
  }
}

}  // namespace
}  // namespace ab
