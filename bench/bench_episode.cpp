// Throughput of whole episodes: simulated seconds per wall-clock second of the built-in store's
// waypoint episode (lidar on at 10 Hz), on one thread and on several at once, and of the
// autonomous pick mission (scenarios/autonomous.yaml: camera, map, planner, arm) on one thread.
#include <benchmark/benchmark.h>

#include <string>

#include "core/batch/episode.hpp"
#include "core/batch/worker_resources.hpp"
#include "core/camera/llvmpipe_settings.hpp"
#include "core/perception/opencv_threads.hpp"
#include "core/scenario/load.hpp"
#include "core/score/metrics.hpp"

namespace {

const ab::Scenario& groceryScenario() {
  // Loaded once per process; read-only afterwards and shared by the benchmark threads, as the
  // batch runner shares it. (A benchmark fixture, not a cache in the product.)
  static const ab::ScenarioSet set = ab::loadScenario("");
  return set.configs.front();
}

const ab::Scenario& autonomousScenario() {
  static const ab::ScenarioSet set =
      ab::loadScenario(std::string(AB_SOURCE_DIR) + "/scenarios/autonomous.yaml");
  return set.configs.front();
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
  state.counters["sim_s_per_episode"] = sim_s / episodes;
  state.counters["blocks_per_episode"] = collected / episodes;
}

void BM_WaypointEpisode(benchmark::State& state) { runEpisodes(state, groceryScenario()); }
BENCHMARK(BM_WaypointEpisode)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);

void BM_AutonomousEpisode(benchmark::State& state) { runEpisodes(state, autonomousScenario()); }
BENCHMARK(BM_AutonomousEpisode)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

// As the CLI's main: the camera's rasteriser pinned before any GL context exists, and OpenCV
// kept in the episode's thread.
int main(int argc, char** argv) {
  ab::applyLlvmpipeSettings();
  ab::runOpenCvSerially();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
