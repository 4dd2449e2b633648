// Canonical task text and its FNV-1a digest; see digest.hpp and load.hpp.
#include "sim/scenario/digest.hpp"

#include <algorithm>
#include <cstdio>

#include "sim/scenario/fields.hpp"
#include "sim/scenario/walk.hpp"

namespace ab {

std::string taskText(const Scenario& scenario) {
  Scenario copy = scenario;  // the tables bind to mutable structs; text() only reads them
  Table task;
  for (Field& f : scenarioFields(copy)) {
    const std::string& k = f.key;
    const bool keep = k == "seed" || k.rfind("world.", 0) == 0 || k.rfind("mission.", 0) == 0 ||
                      k.rfind("sim.", 0) == 0 || k.rfind("score.", 0) == 0 ||
                      k.rfind("randomize.", 0) == 0;
    // A mission without parameters of its own (every built-in) digests as before missions
    // could have them, so results made then still compare with results made now.
    if (k == "mission.params" && scenario.mission.params.values().empty()) continue;
    if (keep) task.push_back(std::move(f));
  }
  return tableText(task);
}

std::string scenarioDigest(const std::vector<Scenario>& configs) {
  // A sweep over robot or control keys repeats the same task; hashing distinct tasks makes such
  // a sweep digest like a single run of the same task.
  std::vector<std::string> tasks;
  for (const Scenario& s : configs) {
    std::string t = taskText(s);
    if (std::find(tasks.begin(), tasks.end(), t) == tasks.end()) tasks.push_back(std::move(t));
  }
  std::uint64_t h = fnv1a64("aislebench-scenario-v1\n");
  for (const std::string& t : tasks) h = fnv1a64(t + "--\n", h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace ab
