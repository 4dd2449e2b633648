// What a plugin costs: the reference project's waypoint episode (scenarios/reference-waypoints.yaml,
// velocity matching on) driven by the built-in bearing controller and by the same controller
// rebuilt as a plugin (tests/plugins/bearing_plugin.cpp, loaded with dlopen as `run --plugin`
// does). Each iteration runs one episode with each, alternating, so both see the same machine;
// the rows must be identical (else the benchmark fails), and overhead_pct is the plugin's extra
// CPU time per episode (the thread's own CPU clock: other processes' load does not count).
#include <benchmark/benchmark.h>

#include <time.h>

#include <cstring>
#include <string>

#include "batch/plugins/plugins.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/worker_resources.hpp"
#include "sim/scenario/load.hpp"

namespace {

struct Variants {
  ab::Components components = ab::componentsWithBuiltins();
  ab::ScenarioSet builtin, plugin;
};

// Loaded once per process and only read afterwards (a benchmark fixture).
const Variants& variants() {
  static const Variants v = [] {
    Variants made;
    ab::loadPlugin(AB_BEARING_PLUGIN, made.components);
    const std::string file = std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml";
    ab::LoadOptions options;
    options.components = &made.components;
    options.overrides = {{"control.velocity_matching", "true"}};
    made.builtin = ab::loadScenario(file, options);
    options.overrides.push_back({"control.controller", "plugin_bearing"});
    // Its own parameters as the route's control section sets the built-in's.
    options.overrides.push_back({"control.params.velocity_matching", "1"});
    options.overrides.push_back({"control.params.bearing_retry_rad", "0.05"});
    made.plugin = ab::loadScenario(file, options);
    return made;
  }();
  return v;
}

double threadCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

bool sameRow(const ab::EpisodeRow& a, const ab::EpisodeRow& b) {
  return a.status == b.status && a.metrics.size() == b.metrics.size() &&
         std::memcmp(a.metrics.data(), b.metrics.data(), a.metrics.size() * sizeof(double)) == 0;
}

void BM_PluginController(benchmark::State& state) {
  const Variants& v = variants();
  ab::WorkerResources resources;
  double builtin_s = 0.0, plugin_s = 0.0, episodes = 0.0;
  int episode = 0;
  const auto timed = [&resources](const ab::Scenario& s, int k, double& total_s) {
    const double t0 = threadCpu_s();
    ab::EpisodeOutput out = ab::runEpisode(s, 0, k, false, &resources);
    total_s += threadCpu_s() - t0;
    return out;
  };
  for (auto _ : state) {
    const ab::EpisodeOutput a = timed(v.builtin.configs.front(), episode, builtin_s);
    const ab::EpisodeOutput b = timed(v.plugin.configs.front(), episode, plugin_s);
    if (!sameRow(a.row, b.row)) state.SkipWithError("the plugin's row differs from the built-in's");
    ++episode;
    ++episodes;
  }
  state.counters["builtin_ms_per_episode"] = 1e3 * builtin_s / episodes;
  state.counters["plugin_ms_per_episode"] = 1e3 * plugin_s / episodes;
  state.counters["overhead_pct"] = 100.0 * (plugin_s - builtin_s) / builtin_s;
}
BENCHMARK(BM_PluginController)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(40);

}  // namespace

BENCHMARK_MAIN();
