// Throughput of whole episodes: simulated seconds per wall-clock second of the built-in store's
// waypoint episode (lidar on at 10 Hz), on one thread and on several at once, and of the
// autonomous pick mission (scenarios/autonomous.yaml: camera, map, planner, arm) on one thread
// and on two (the batch runner's throughput on a 2-core machine). BM_AutonomousCostFloor prints
// per episode its CPU time beside its cost floor (episode_cost_floor.hpp). BM_AutonomousFidelity
// prices the sensor and step rates the speed target could trade (a sim-s per wall-s target):
// each variant is the autonomous scenario with --set overrides, and reports its blocks beside
// its speed.
#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/episode_cost_floor.hpp"
#include "robot/perception/opencv_threads.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/worker_resources.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace {

const ab::Scenario& groceryScenario() {
  // Loaded once per process; read-only afterwards and shared by the benchmark threads, as the
  // batch runner shares it. (A benchmark fixture, not a cache in the product.)
  static const ab::ScenarioSet set = ab::loadScenario("");
  return set.configs.front();
}

// scenarios/autonomous.yaml with these --set overrides; 0 is the file as shipped. Loaded once per
// process, read-only afterwards and shared by the benchmark threads.
const ab::Scenario& autonomousVariant(int variant) {
  static const std::vector<std::vector<ab::Override>> kVariants = {
      {},
      {{"robot.sensors.camera.rate_hz", "1"}},
      {{"robot.sensors.lidar.rate_hz", "5"}},
      {{"sim.physics_step_s", "0.032"}},
      {{"robot.sensors.camera.rate_hz", "1"},
       {"robot.sensors.lidar.rate_hz", "5"},
       {"sim.physics_step_s", "0.032"}}};
  static const std::vector<ab::ScenarioSet> sets = [] {
    std::vector<ab::ScenarioSet> v;
    for (const std::vector<ab::Override>& o : kVariants) {
      ab::LoadOptions options;
      options.overrides = o;
      v.push_back(
          ab::loadScenario(std::string(AB_SOURCE_DIR) + "/scenarios/autonomous.yaml", options));
    }
    return v;
  }();
  return sets.at(static_cast<std::size_t>(variant)).configs.front();
}

void runEpisodes(benchmark::State& state, const ab::Scenario& scenario) {
  const int sim_time = ab::metricIndex("sim_time_s");
  const int blocks = ab::metricIndex("blocks_collected");
  double sim_s = 0.0, collected = 0.0, episodes = 0.0;
  int episode = state.thread_index() * 100000;
  ab::WorkerResources resources;  // one GL context per thread, as the batch runner keeps
  for (auto _ : state) {
    const ab::EpisodeOutput out = ab::runEpisode(scenario, 0, episode++, false, &resources);
    sim_s += out.row.metrics[static_cast<std::size_t>(sim_time)];
    collected += out.row.metrics[static_cast<std::size_t>(blocks)];
    ++episodes;
    if (out.row.status == ab::EpisodeStatus::Error) state.SkipWithError(out.row.message.c_str());
    benchmark::DoNotOptimize(out.row.metrics.data());
  }
  // kIsRate divides by wall time; summed over threads it is the whole machine's throughput.
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  // Per-episode figures are each thread's mean, averaged over the threads.
  state.counters["sim_s_per_episode"] =
      benchmark::Counter(sim_s / episodes, benchmark::Counter::kAvgThreads);
  state.counters["blocks_per_episode"] =
      benchmark::Counter(collected / episodes, benchmark::Counter::kAvgThreads);
}

void BM_WaypointEpisode(benchmark::State& state) { runEpisodes(state, groceryScenario()); }
BENCHMARK(BM_WaypointEpisode)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);

void BM_AutonomousEpisode(benchmark::State& state) { runEpisodes(state, autonomousVariant(0)); }
BENCHMARK(BM_AutonomousEpisode)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Threads(1)
    ->Threads(2);

// Per episode of scenarios/autonomous.yaml: its CPU time through runEpisode beside its cost
// floor, the physics steps, lidar rays, map cell updates and camera pixels it computed at their
// primitives' cost measured in the same run (episode_cost_floor.hpp; that instrumented run is
// not timed). cpu_per_floor is the quotable figure: what everything else adds.
void BM_AutonomousCostFloor(benchmark::State& state) {
  const ab::Scenario& scenario = autonomousVariant(0);
  const int sim_time = ab::metricIndex("sim_time_s");
  const int blocks = ab::metricIndex("blocks_collected");
  ab::WorkerResources resources;
  double cpu_s = 0.0, floor_s = 0.0, sim_s = 0.0;
  int episode = 0;
  for (auto _ : state) {
    const double t0 = ab::bench::threadCpu_s();
    const ab::EpisodeOutput out = ab::runEpisode(scenario, 0, episode, false, &resources);
    const double cpu = ab::bench::threadCpu_s() - t0;
    const ab::bench::EpisodeCosts c = ab::bench::measureEpisodeCosts(scenario, episode, resources);
    const double row_sim_s = out.row.metrics[static_cast<std::size_t>(sim_time)];
    if (out.row.status == ab::EpisodeStatus::Error) state.SkipWithError(out.row.message.c_str());
    if (c.sim_s != row_sim_s ||
        c.blocks_in_basket != out.row.metrics[static_cast<std::size_t>(blocks)])
      state.SkipWithError("the instrumented loop did not run the episode runEpisode ran");
    const double map_s = static_cast<double>(c.map_cells) * c.map_cell_s;
    std::printf(
        "episode %d: %.1f sim s, CPU %.3f s (%.0fx), floor %.3f s, CPU/floor %.2f | physics %ld "
        "steps x %.2f us = %.3f s | lidar %ld rays x %.1f ns = %.3f s | map %llu cells x %.1f "
        "ns = %.3f s | camera %ld px x %.1f ns = %.3f s (%ld frames)%s\n",
        episode, c.sim_s, cpu, c.sim_s / cpu, c.floor_s(), cpu / c.floor_s(), c.physics_steps,
        1e6 * c.physics_s / std::max(1L, c.physics_steps), c.physics_s, c.rays,
        1e9 * c.lidar_s / std::max(1L, c.rays), c.lidar_s,
        static_cast<unsigned long long>(c.map_cells), 1e9 * c.map_cell_s, map_s, c.pixels,
        1e9 * c.camera_s / std::max(1L, c.pixels), c.camera_s, c.frames,
        episode == 0 ? " | the worker's first: its CPU includes the reach analysis, once per worker"
                     : "");
    std::fflush(stdout);
    cpu_s += cpu;
    floor_s += c.floor_s();
    sim_s += c.sim_s;
    ++episode;
  }
  state.counters["cpu_s_per_episode"] = benchmark::Counter(cpu_s / episode);
  state.counters["floor_s_per_episode"] = benchmark::Counter(floor_s / episode);
  state.counters["cpu_per_floor"] = benchmark::Counter(cpu_s / floor_s);
  state.counters["sim_s_per_cpu_s"] = benchmark::Counter(sim_s / cpu_s);
}
BENCHMARK(BM_AutonomousCostFloor)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(4);

// Argument: 0 as shipped; 1 camera at 1 Hz (shipped 2); 2 lidar at 5 Hz (shipped 10); 3 physics
// step 32 ms, the reference project's Webots basicTimeStep (shipped 16 ms); 4 all three. Four
// episodes price the speed; what a variant costs in blocks and collisions takes the 50-episode
// batch
// (`aislebench run scenarios/autonomous.yaml --set ...`).
void BM_AutonomousFidelity(benchmark::State& state) {
  runEpisodes(state, autonomousVariant(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_AutonomousFidelity)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(4)
    ->DenseRange(0, 4);

}  // namespace

// As the CLI's main: the camera's rasteriser pinned before any GL context exists, OpenCV kept
// in the episode's thread, OMPL's Info line per plan silenced.
int main(int argc, char** argv) {
  ab::applyLlvmpipeSettings();
  ab::runOpenCvSerially();
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
