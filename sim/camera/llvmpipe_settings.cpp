// The renderer's Mesa environment variables; see llvmpipe_settings.hpp.
#include "sim/camera/llvmpipe_settings.hpp"

#include <cstdlib>
#include <string>

namespace ab {
namespace {

struct Setting {
  const char* name;
  const char* value;
};
constexpr Setting kSettings[] = {{"GALLIUM_DRIVER", "llvmpipe"},
                                 {"LP_NUM_THREADS", "0"},
                                 {"GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1"}};

}  // namespace

void applyLlvmpipeSettings() {
  for (const Setting& s : kSettings) setenv(s.name, s.value, 1);
}

std::string llvmpipeSettingsProblem() {
  std::string problem;
  for (const Setting& s : kSettings) {
    const char* v = std::getenv(s.name);
    if (!v || std::string(v) != s.value)
      problem += std::string(problem.empty() ? "" : "; ") + s.name + " must be '" + s.value +
                 "' (is '" + (v ? v : "unset") + "')";
  }
  return problem;
}

}  // namespace ab
