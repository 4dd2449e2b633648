// Mapping, localisation and exploration on the built-in store: the cost of one map update per
// sweep (both rules; one sweep repeated, and a route's sweeps), one MCL run, one frontier
// extraction and one exploration goal; and, run once each, the figures as counters (map
// scores along the reference project's route, MCL vs odometry on a drifting robot, coverage of
// frontier exploration), driving ab::SimWorld as episodes do.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "robot/mapping/explorer.hpp"
#include "robot/mapping/frontiers.hpp"
#include "robot/mapping/grid_search.hpp"
#include "robot/mapping/likelihood_field.hpp"
#include "robot/mapping/occupancy_grid.hpp"
#include "robot/mapping/particle_filter.hpp"
#include "robot/mapping/true_map.hpp"
#include "robot/stack/odometry.hpp"
#include "robot/stack/route_follower.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/map_score.hpp"
#include "sim/world/sim_world.hpp"

namespace {

using namespace ab;

const Scenario& store() {
  // Loaded once per process, read-only afterwards (a benchmark fixture, not a product cache).
  static const ScenarioSet set = loadScenario("");
  return set.configs.front();
}

// One sweep from the start pose of the store.
LidarScan firstScan(const Scenario& s) {
  SimWorld sim(s, drawEpisodeSetup(s, 1));
  return *sim.lidar();
}

// A simulated robot run: odometry, optional MCL, the built map, a route follower; the pose
// belief (MCL's when it runs, else odometry's) drives both the map and the controller.
class Drive {
 public:
  Drive(const Scenario& s, std::uint64_t seed, bool mcl)
      : s_(s),
        setup_(drawEpisodeSetup(s, seed)),
        sim_(s, setup_),
        odometry_(s.odometry),
        follower_(s.control, s.odometry),
        geometry_(floorGeometry(s.world, s.mapping.resolution_m)),
        truth_(rasterizeWorld(s.world, geometry_)),
        region_(reachableFree(truth_, setup_.robot.start.x_m, setup_.robot.start.y_m)),
        map_(geometry_, s.mapping),
        start_(setup_.robot.start) {
    odometry_.reset(sim_.encoders(), compass());
    if (mcl) {
      mcl_.emplace(s.localization, start_, deriveEpisodeSeed(seed, 0, 8));
      mcl_->setMap(truth_);  // localization.map: known
    }
  }

  Pose2 odometryWorld() const { return start_.compose(odometry_.pose()); }
  Pose2 belief() const { return mcl_ ? mcl_->estimate() : odometryWorld(); }
  Pose2 truth() const { return sim_.truth().pose; }
  double time_s() const { return sim_.time_s(); }
  MapScores scores() const {
    return scoreMap(truth_, map_.obstacles(), map_.observedMask(), region_);
  }
  const OccupancyGrid& map() const { return map_; }
  // Keep every sweep added to the map, with the pose it was added at.
  void record() { record_ = true; }
  const std::vector<std::pair<LidarScan, Pose2>>& sweeps() const { return sweeps_; }

  // Follows `route` (world frame) until done or `until_s`; sums squared position errors.
  bool follow(std::vector<RoutePoint> route, double until_s) {
    const Pose2 b = belief();
    follower_.start(std::move(route), {b.x_m, b.y_m});
    const int substeps =
        static_cast<int>(std::lround(s_.sim.control_step_s / s_.sim.physics_step_s));
    while (sim_.time_s() < until_s) {
      odometry_.update(sim_.encoders(), compass(), applied_);
      const LidarScan* scan = sim_.lidar();
      if (mcl_) mcl_->update(odometry_.pose(), scan);
      const Pose2 pose = belief();
      if (scan) {
        map_.integrate(*scan, pose);
        if (record_) sweeps_.push_back({*scan, pose});
      }
      const Pose2 t = truth(), o = odometryWorld();
      odo_sq_ += std::pow(o.x_m - t.x_m, 2) + std::pow(o.y_m - t.y_m, 2);
      belief_sq_ += std::pow(pose.x_m - t.x_m, 2) + std::pow(pose.y_m - t.y_m, 2);
      ++samples_;
      std::string event;
      applied_ = follower_.step(pose, odometry_.measuredSpeeds(), s_.sim.control_step_s, &event);
      if (follower_.done()) return true;
      sim_.command(applied_);
      for (int k = 0; k < substeps; ++k) sim_.step();
    }
    return false;
  }
  double odometryRms() const { return std::sqrt(odo_sq_ / samples_); }
  double beliefRms() const { return std::sqrt(belief_sq_ / samples_); }
  int collisions() const { return sim_.collisions(); }

 private:
  CompassReading compass() {
    return s_.odometry.heading == HeadingSource::Compass ? sim_.compass() : CompassReading{};
  }

  const Scenario& s_;
  EpisodeSetup setup_;
  SimWorld sim_;
  Odometry odometry_;
  RouteFollower follower_;
  GridGeometry geometry_;
  BinaryGrid truth_;
  std::vector<std::uint8_t> region_;
  OccupancyGrid map_;
  Pose2 start_;
  std::optional<MonteCarloLocalizer> mcl_;
  WheelCommand applied_;
  double odo_sq_ = 0.0, belief_sq_ = 0.0;
  long samples_ = 0;
  bool record_ = false;
  std::vector<std::pair<LidarScan, Pose2>> sweeps_;
};

// The reference project's waypoints (odometry frame) mapped into the world through the start pose.
std::vector<RoutePoint> seedRouteWorld(const Scenario& s) {
  std::vector<RoutePoint> route;
  for (const Waypoint& w : s.mission.waypoints) {
    const Pose2 p = s.robot.start.compose({w.x_m, w.y_m, 0.0});
    route.push_back({{p.x_m, p.y_m}, w.action >= 0, w.action});
  }
  return route;
}

void BM_MapUpdate(benchmark::State& state) {
  Scenario s = store();
  s.mapping.rule = state.range(0) == 0 ? "hit_count" : "logodds";
  const LidarScan scan = firstScan(s);
  OccupancyGrid map(floorGeometry(s.world, s.mapping.resolution_m), s.mapping);
  for (auto _ : state) map.integrate(scan, s.robot.start);
  state.SetLabel(state.range(0) == 0 ? "seed rule, 667 rays" : "logodds, 667 rays");
}
BENCHMARK(BM_MapUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The sweeps of the first 30 s of the reference route, one after the other into a fresh map: unlike
// BM_MapUpdate's one sweep over and over, each beam's cell pattern is new to the CPU's branch
// predictor, as in an episode.
void BM_MapUpdateRoute(benchmark::State& state) {
  Scenario s = store();
  s.mapping.rule = state.range(0) == 0 ? "hit_count" : "logodds";
  Drive d(s, 1, false);
  d.record();
  d.follow(seedRouteWorld(s), 30.0);
  const GridGeometry g = floorGeometry(s.world, s.mapping.resolution_m);
  for (auto _ : state) {
    OccupancyGrid map(g, s.mapping);
    for (const auto& [scan, pose] : d.sweeps()) map.integrate(scan, pose);
    benchmark::DoNotOptimize(map.value(0, 0));
  }
  state.counters["sweeps"] = static_cast<double>(d.sweeps().size());
}
BENCHMARK(BM_MapUpdateRoute)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MclUpdate(benchmark::State& state) {
  Scenario s = store();
  s.localization.particles = static_cast<int>(state.range(0));
  const LidarScan scan = firstScan(s);
  const GridGeometry g = floorGeometry(s.world, s.mapping.resolution_m);
  MonteCarloLocalizer mcl(s.localization, s.robot.start, 1);
  mcl.setMap(rasterizeWorld(s.world, g));
  mcl.update({}, nullptr);
  bool forward = true;
  for (auto _ : state) {
    // Alternating odometry 0.15 m apart: every call is a full filter run.
    mcl.update({forward ? 0.15 : 0.0, 0.0, 0.0}, &scan);
    forward = !forward;
  }
  state.SetLabel(std::to_string(s.localization.beams) + " beams");
}
BENCHMARK(BM_MclUpdate)->Arg(100)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);

// The map after the first 20 s of the reference route: frontiers all around the first aisle.
CellMap partialStoreMap() {
  Drive d(store(), 1, false);
  d.follow(seedRouteWorld(store()), 20.0);
  return d.map().cellMap();
}

void BM_FrontierExtraction(benchmark::State& state) {
  const CellMap map = partialStoreMap();
  std::size_t clusters = 0;
  for (auto _ : state)
    clusters = frontierClusters(map, store().exploration.min_frontier_cells).size();
  state.counters["clusters"] = static_cast<double>(clusters);
}
BENCHMARK(BM_FrontierExtraction)->Unit(benchmark::kMillisecond);

void BM_ExplorationGoal(benchmark::State& state) {
  const CellMap map = partialStoreMap();
  ExplorationParams p = store().exploration;
  const FrontierGoal rule =
      state.range(0) == 0 ? FrontierGoal::Nearest : FrontierGoal::InformationGain;
  for (auto _ : state) {
    Explorer e(p, rule, 1);
    benchmark::DoNotOptimize(e.next(map, store().robot.start).path_m);
  }
  state.SetLabel(state.range(0) == 0 ? "nearest (inflate + Dijkstra + frontiers)"
                                     : "information gain");
}
BENCHMARK(BM_ExplorationGoal)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Path distances over the whole store's free space, inflated as exploration does (the late
// searches of an exploration run); arg 1 reuses the buffers as the explorer does.
void BM_GridDijkstra(benchmark::State& state) {
  const Scenario& s = store();
  const GridGeometry g = floorGeometry(s.world, s.mapping.resolution_m);
  const BinaryGrid blocked = inflate(rasterizeWorld(s.world, g), 0.45);
  const int sx = g.cellX(s.robot.start.x_m), sy = g.cellY(s.robot.start.y_m);
  GridDijkstra search;
  PathField field;
  for (auto _ : state) {
    if (state.range(0) == 1)
      search.run(blocked, sx, sy, field);
    else
      field = gridDijkstra(blocked, sx, sy);
    benchmark::DoNotOptimize(field.distance_m.data());
  }
  std::size_t reached = 0;
  for (std::size_t i = 0; i < g.cells(); ++i) reached += field.reachable(i) ? 1 : 0;
  state.counters["cells_reached"] = static_cast<double>(reached);
}
BENCHMARK(BM_GridDijkstra)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void report(benchmark::State& state, const Drive& d) {
  const MapScores m = d.scores();
  state.counters["map_accuracy"] = m.accuracy;
  state.counters["map_coverage"] = m.coverage;
  state.counters["false_obstacle_rate"] = m.false_obstacle_rate;
  state.counters["missed_obstacle_rate"] = m.missed_obstacle_rate;
  state.counters["sim_time_s"] = d.time_s();
  state.counters["collisions"] = d.collisions();
}

// The reference route with encoder odometry at default noise; arg: 0 seed rule, 1 log-odds.
void BM_StoreRouteMap(benchmark::State& state) {
  Scenario s = store();
  s.mapping.rule = state.range(0) == 0 ? "hit_count" : "logodds";
  for (auto _ : state) {
    Drive d(s, 1, false);
    d.follow(seedRouteWorld(s), s.sim.max_time_s);
    report(state, d);
    state.counters["odometry_rmse_m"] = d.odometryRms();
  }
}
BENCHMARK(BM_StoreRouteMap)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

// The reference route with a 1 % wheel-diameter error: odometry alone vs MCL on the known map.
void BM_StoreRouteDrift(benchmark::State& state) {
  Scenario s = store();
  s.robot.base.wheel_diameter_ratio = 1.01;
  for (auto _ : state) {
    Drive d(s, 1, state.range(0) == 1);
    d.follow(seedRouteWorld(s), s.sim.max_time_s);
    const Pose2 t = d.truth(), o = d.odometryWorld(), b = d.belief();
    report(state, d);
    state.counters["odometry_rmse_m"] = d.odometryRms();
    state.counters["odometry_final_m"] = std::hypot(o.x_m - t.x_m, o.y_m - t.y_m);
    state.counters["belief_rmse_m"] = d.beliefRms();
    state.counters["belief_final_m"] = std::hypot(b.x_m - t.x_m, b.y_m - t.y_m);
  }
  state.SetLabel(state.range(0) == 1 ? "mcl (known map)" : "odometry");
}
BENCHMARK(BM_StoreRouteDrift)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

// Frontier exploration from the start until 95 % coverage, no reachable frontier, or the
// budget; between goals the robot follows the explorer's taut path.
void BM_StoreExploration(benchmark::State& state) {
  Scenario s = store();
  const auto rule = static_cast<FrontierGoal>(state.range(0));  // as FrontierGoal's order
  s.exploration.inflation_radius_m = 0.45;  // footprint 0.272 m + room for the lagging wheel's arcs
  // 1800 s: the reference project's bearing controller with the default wheel lag covers about 5 m
  // per goal in a minute, and the store needs some 25 goals.
  s.exploration.budget_s = 1800.0;
  const bool mcl = state.range(1) == 1;
  for (auto _ : state) {
    Drive d(s, 1, mcl);
    Explorer explorer(s.exploration, rule, 3);
    int goals = 0;
    bool done = false;
    d.follow({{{s.robot.start.x_m + 0.01, s.robot.start.y_m}, true}}, 1.0);  // first sweep
    while (d.time_s() < s.exploration.budget_s &&
           d.scores().coverage < s.exploration.coverage_goal) {
      const ExplorationGoal g = explorer.next(d.map().cellMap(), d.belief());
      if (g.done) {
        done = true;
        break;
      }
      std::vector<RoutePoint> route;
      for (const Eigen::Vector2d& p : g.waypoints) route.push_back({{p.x(), p.y()}});
      if (route.empty()) continue;
      route.back().stop = true;
      d.follow(std::move(route), std::min(s.exploration.budget_s, d.time_s() + 60.0));
      ++goals;
    }
    report(state, d);
    state.counters["goals"] = goals;
    state.counters["frontiers_exhausted"] = done ? 1 : 0;
    state.counters["belief_rmse_m"] = d.beliefRms();
  }
}
BENCHMARK(BM_StoreExploration)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({0, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
