// Cost of one plan per planner on the built-in store's true map (Google Benchmark), and with
// `--table N` the planner × smoother quality table over N seeded start/goal pairs across aisles.
//   bench_planning                        timings (plus inflation and visibility-graph build)
//   bench_planning --table 50 [--ompl-log FILE]   markdown table on stdout, OMPL log optional
#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "robot/mapping/true_map.hpp"
#include "robot/planning/builtin_smoothers.hpp"
#include "robot/planning/cspace.hpp"
#include "robot/planning/plan.hpp"
#include "robot/planning/planner_registry.hpp"
#include "robot/planning/seeded_ompl.hpp"
#include "robot/planning/smoothing.hpp"
#include "sim/grading/ompl_benchmark_log.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/path_quality.hpp"

namespace {

using Eigen::Vector2d;

// The store, its true map at 0.05 m and the inflated configuration space with its reference.
struct Store {
  ab::Scenario scenario = ab::loadScenario("").configs.front();
  ab::BinaryGrid raw = ab::rasterizeWorld(scenario.world, ab::floorGeometry(scenario.world, 0.05));
  double radius_m = scenario.robot.base.footprint_radius_m + scenario.planner.margin_m;
  ab::VisibilityGraph graph{ab::inflateGrid(raw, radius_m)};
};

const Store& store() {
  static const Store s;  // a benchmark fixture, built once per process; read-only afterwards
  return s;
}

// Start/goal candidates in the world frame: the robot's start (-5, 0), the reference project's
// waypoints (odometry frame, x forward from the start: world = (-5 + x, y)) and one point in each
// other aisle and at the store's ends.
std::vector<Vector2d> storePoints() {
  std::vector<Vector2d> pts = {{-5.0, 0.0}};
  const double odo[][2] = {{0, 2.4},     {1.16, 2.63}, {6.724, 3.05}, {7.342, 3.07}, {7.34, 1.8},
                           {5.72, 1.46}, {2.6, 1.03},  {2.52, 1.06},  {0, 1.10}};
  for (const auto& w : odo) pts.emplace_back(-5.0 + w[0], w[1]);
  for (const Vector2d& p : {Vector2d(4.0, -1.975), Vector2d(4.0, -5.75), Vector2d(4.0, 5.75),
                            Vector2d(12.8, 0.0), Vector2d(-10.0, -5.0), Vector2d(-10.0, 5.0)})
    pts.push_back(p);
  return pts;
}

struct Pair {
  Vector2d start, goal;
};

// Pair k: two distinct valid candidates drawn from ab::Rng(k).
Pair pairFor(std::uint64_t k, const std::vector<Vector2d>& pts, const ab::BinaryGrid& cspace) {
  ab::Rng rng(k);
  while (true) {
    const auto i = rng.below(pts.size());
    const auto j = (i + 1 + rng.below(pts.size() - 1)) % pts.size();
    if (ab::pointFreeWorld(cspace, pts[i]) && ab::pointFreeWorld(cspace, pts[j]))
      return {pts[i], pts[j]};
  }
}

void BM_Plan(benchmark::State& state, std::string name) {
  const Store& s = store();
  ab::PlannerParams p = s.scenario.planner;
  p.name = name;
  p.smoother = "shortcut";
  const std::vector<Vector2d> pts = storePoints();
  std::uint64_t k = 0, iterations = 0, checks = 0;
  for (auto _ : state) {
    const Pair pair = pairFor(k, pts, s.graph.cspace());
    const ab::PlanResult r = ab::planPath(s.graph, p, {pair.start, pair.goal, k});
    ++k;
    iterations += r.iterations;
    checks += r.collision_checks;
    benchmark::DoNotOptimize(r.raw_path_m.data());
  }
  state.counters["iterations"] =
      benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
  state.counters["checks"] = benchmark::Counter(double(checks), benchmark::Counter::kAvgIterations);
}

void BM_Inflate(benchmark::State& state) {
  const Store& s = store();
  for (auto _ : state) benchmark::DoNotOptimize(ab::inflateGrid(s.raw, s.radius_m).occupied.data());
}

void BM_VisibilityGraphBuild(benchmark::State& state) {
  const Store& s = store();
  for (auto _ : state) benchmark::DoNotOptimize(ab::VisibilityGraph(s.graph.cspace()).edges());
  state.counters["corners"] = double(s.graph.corners());
  state.counters["edges"] = double(s.graph.edges());
}

void BM_ShortestPathQuery(benchmark::State& state) {
  const Store& s = store();
  const std::vector<Vector2d> pts = storePoints();
  std::uint64_t k = 0;
  for (auto _ : state) {
    const Pair pair = pairFor(k++, pts, s.graph.cspace());
    benchmark::DoNotOptimize(s.graph.shortestPath(pair.start, pair.goal).length_m);
  }
}

// Planner × smoother table: each planner plans once per pair (smoother none), then every
// smoother runs on that raw path with the plan's simplifier seed.
int table(int pairs, const char* ompl_log) {
  const Store& s = store();
  const std::vector<Vector2d> pts = storePoints();
  const char* smoothers[] = {"none", "shortcut", "bspline", "goal_progress"};
  const char* smoother_names[] = {"none", "shortcut", "bspline", "seed"};
  std::string experiment = "aislebench store pairs ";  // appended: GCC 12 -Wrestrict
  experiment += std::to_string(pairs);
  ab::OmplBenchmarkLog log(experiment);
  log.setExperimentProperty("max iterations INTEGER",
                            std::to_string(s.scenario.planner.max_iterations));
  std::printf("store: %zu corners, %zu visibility edges; budget %d iterations, %d checks\n\n",
              s.graph.corners(), s.graph.edges(), s.scenario.planner.max_iterations,
              s.scenario.planner.max_collision_checks);
  std::printf(
      "| planner | smoother | mean path_ratio | max path_ratio | mean AOL (rad/m) | mean cusps "
      "| failures | below optimum | mean iterations | mean checks | ms/plan |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const ab::PlannerInfo& info : ab::plannerRegistry()) {
    if (!info.deterministic) continue;
    ab::PlannerParams p = s.scenario.planner;
    p.name = std::string(info.name);
    p.smoother = "none";
    // LazyPRM* searches its whole roadmap every iteration (quadratic in the budget): 20000
    // iterations take about a minute per plan here, so the table gives it 2000.
    if (info.name == "lazyprmstar") p.max_iterations = std::min(p.max_iterations, 2000);
    ab::PathQualityAccumulator acc[4];
    double max_ratio[4] = {0, 0, 0, 0};
    double wall_ms = 0.0;
    for (int k = 0; k < pairs; ++k) {
      const Pair pair = pairFor(std::uint64_t(k), pts, s.graph.cspace());
      const auto t0 = std::chrono::steady_clock::now();  // timing column only, not a result
      const ab::PlanResult r = ab::planPath(s.graph, p, {pair.start, pair.goal, std::uint64_t(k)});
      wall_ms +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ab::PathQuality raw_q, smoothed_q;
      for (int m = 0; m < 4; ++m) {
        if (!r.solved) {
          acc[m].addFailure(r.iterations, r.collision_checks);
          continue;
        }
        const auto path =
            ab::builtinSmoothers()
                .make("path smoother", smoothers[m], {s.graph.cspace(), ab::partParams(p.smoother_params, p)})
                ->smooth(r.raw_path_m, ab::derivePlanSeeds(std::uint64_t(k)).simplifier)
                .path_m;
        const ab::PathQuality q = ab::pathQuality(path, r.optimal.length_m, s.raw, 0.05);
        acc[m].addSolved(q, r.iterations, r.collision_checks);
        max_ratio[m] = std::max(max_ratio[m], q.ratio);
        if (m == 0) raw_q = q;
        if (m == 1) smoothed_q = q;
      }
      log.addRun(std::string(info.ompl_name), ab::omplRun(r, raw_q, smoothed_q));
    }
    for (int m = 0; m < 4; ++m) {
      const ab::PathQualitySummary q = acc[m].summary();
      std::printf("| %s | %s | %.4f | %.4f | %.4f | %.2f | %d | %d | %.0f | %.0f | %.1f |\n",
                  std::string(info.name).c_str(), smoother_names[m], q.path_ratio, max_ratio[m],
                  q.path_aol_rad_per_m,
                  double(q.path_cusps) / std::max(1, q.plans - q.plan_failures), q.plan_failures,
                  q.below_optimal, double(q.planner_iterations) / q.plans,
                  double(q.collision_checks) / q.plans, wall_ms / pairs);
      std::fflush(stdout);
    }
  }
  if (ompl_log) log.write(ompl_log);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  int pairs = 0;
  const char* ompl_log = nullptr;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--table") == 0) pairs = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--ompl-log") == 0) ompl_log = argv[i + 1];
  }
  if (pairs > 0) return table(pairs, ompl_log);
  for (const ab::PlannerInfo& info : ab::plannerRegistry())
    if (info.deterministic) {
      std::string name = "BM_Plan/";
      name += info.name;
      benchmark::RegisterBenchmark(name.c_str(), BM_Plan, std::string(info.name))
          ->Unit(benchmark::kMillisecond);
    }
  benchmark::RegisterBenchmark("BM_Inflate", BM_Inflate)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_VisibilityGraphBuild", BM_VisibilityGraphBuild)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ShortestPathQuery", BM_ShortestPathQuery)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
