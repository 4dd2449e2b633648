// Fuzz target: `--set KEY.PATH=VALUE` parsing (parseOverride) and applying the override to a
// small scenario, so the key lookup, YAML value parsing and validation all see the input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ab::LoadOptions options;
    options.overrides.push_back(ab::parseOverride(text));
    (void)ab::loadScenarioText("name: fuzz\nepisodes: 1\n", "fuzz.yaml", options);
  } catch (const std::exception&) {
  }
  return 0;
}
