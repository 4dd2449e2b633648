// What the tool was built from (version, git commit, compiler, library versions) for the
// manifest and --version, and where the shipped scenarios are.
#pragma once

#include <string>

#include "batch/results/manifest.hpp"

namespace ab {

BuildInfo buildInfo();

// Where the shipped scenarios are: PREFIX/share/aislebench/scenarios beside an installed tool or
// Python module, else the source tree's scenarios/ as configured (AB_SCENARIO_DIR).
std::string scenarioDir();

}  // namespace ab
