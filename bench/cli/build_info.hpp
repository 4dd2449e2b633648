// What the tool was built from (version, git commit, compiler, library versions) for the
// manifest and --version, and where the source tree's scenarios/ directory is.
#pragma once

#include <string>

#include "core/batch/manifest.hpp"

namespace ab::cli {

BuildInfo buildInfo();

// The source tree's scenarios/ directory as configured (AB_SCENARIO_DIR).
std::string scenarioDir();

}  // namespace ab::cli
