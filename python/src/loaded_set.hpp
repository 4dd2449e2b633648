// What the batch bindings share with the stepper's: a component registry as Python holds it
// and a scenario set loaded against it (kept alive together: episodes make their parts from the
// registry).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "batch/plugins/plugin_registry.hpp"
#include "sim/episode/worker_resources.hpp"

namespace ab::python {

struct Registry {
  Registry();
  std::shared_ptr<PluginRegistry> plugins;
};

struct LoadedSet {
  std::shared_ptr<PluginRegistry> plugins;
  ScenarioSet set;
  // For rows run one list at a time in this process (a worker process's share of a batch): what
  // a worker thread keeps between its episodes (the reach analysis, the renderer), kept here
  // between the lists. Reusing it changes no result.
  std::shared_ptr<WorkerResources> resources = std::make_shared<WorkerResources>();
};

// As `aislebench run PATH --set ... --seed ... -n ...` loads it; PATH may be a shipped name.
LoadedSet loadSet(const Registry& registry, const std::string& path,
                  const std::vector<std::string>& sets, std::optional<std::uint64_t> seed,
                  std::optional<int> episodes);

}  // namespace ab::python
