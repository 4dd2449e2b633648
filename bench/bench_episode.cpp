// Throughput of whole episodes: simulated seconds per wall-clock second of the built-in store's
// waypoint episode (lidar on at 10 Hz), on one thread and on several at once.
#include <benchmark/benchmark.h>

#include "core/batch/episode.hpp"
#include "core/scenario/load.hpp"
#include "core/score/metrics.hpp"

namespace {

const ab::Scenario& groceryScenario() {
  // Loaded once per process; read-only afterwards and shared by the benchmark threads, as the
  // batch runner shares it. (A benchmark fixture, not a cache in the product.)
  static const ab::ScenarioSet set = ab::loadScenario("");
  return set.configs.front();
}

void BM_WaypointEpisode(benchmark::State& state) {
  const ab::Scenario& scenario = groceryScenario();
  const int sim_time = ab::metricIndex("sim_time_s");
  double sim_s = 0.0;
  int episode = state.thread_index() * 100000;
  for (auto _ : state) {
    const ab::EpisodeOutput out = ab::runEpisode(scenario, 0, episode++, false);
    sim_s += out.row.metrics[static_cast<std::size_t>(sim_time)];
    benchmark::DoNotOptimize(out.row.metrics.data());
  }
  // kIsRate divides by wall time; summed over threads it is the whole machine's throughput.
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WaypointEpisode)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);

}  // namespace

BENCHMARK_MAIN();
