// Fuzz target: the Webots importer. Any world it accepts must give a scenario YAML that the
// loader accepts too (abort otherwise: that is an importer bug, not bad input).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "sim/scenario/load.hpp"
#include "webots/importer/webots_import.hpp"
#include "webots/importer/webots_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ab::WebotsImport in;
  try {
    in = ab::importWebotsWorld(std::string_view(reinterpret_cast<const char*>(data), size),
                               "fuzz.wbt");
  } catch (const std::exception&) {
    return 0;
  }
  const std::string yaml = ab::webotsScenarioYaml(in, "fuzz", "fuzz.wbt");
  try {
    (void)ab::loadScenarioText(yaml, "imported.yaml");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "importer output rejected: %s\n%s\n", e.what(), yaml.c_str());
    std::abort();
  }
  return 0;
}
