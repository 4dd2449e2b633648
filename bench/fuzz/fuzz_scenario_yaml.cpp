// Fuzz target: the scenario YAML loader (loadScenarioText). Bad input must end as InputError
// (or another std::exception, which the tool reports as exit 2), never a crash, hang or leak.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)ab::loadScenarioText(text, "fuzz.yaml");
  } catch (const std::exception&) {
  }
  return 0;
}
