// Speed of `import-webots` on a generated 5 MB world (thousands of Solids with shapes, hidden
// physics fields, DEF/USE and cabinets), the size of real store worlds. Target: < 1 s.
#include <benchmark/benchmark.h>

#include <string>

#include "webots/importer/webots_import.hpp"

namespace {

std::string bigWorld(std::size_t bytes) {
  std::string w =
      "#VRML_SIM R2023b utf8\nEXTERNPROTO \"webots://projects/objects/cabinet/"
      "protos/Cabinet.proto\"\nFloor { size 200 200 }\n";
  w += "DEF LOOK PBRAppearance { baseColor 0.8 0.2 0.1 roughness 0.4 }\n";
  for (int i = 0; w.size() < bytes; ++i) {
    const std::string x = std::to_string(i % 97) + "." + std::to_string(i % 10);
    const std::string y = std::to_string((i / 97) % 89);
    if (i % 50 == 0)
      w += "Cabinet { translation " + x + " " + y +
           " 0 rotation 0 0 1 1.5708 rowsHeights "
           "[0.5 0.5 0.5] columnsWidths [2 0.17] layout [\"Shelf (1, 2, 2, 0)\"] }\n";
    w += "Solid {\n  translation " + x + " " + y +
         " 0.575\n  rotation 0 0 1 0.3\n  children [\n"
         "    Pose { translation 0 0 0.01 children [ Shape {\n      appearance " +
         std::string(i % 3 == 0 ? "USE LOOK" : "PBRAppearance { baseColor 1 1 0 }") +
         "\n      geometry Box { size 0.07 0.07 0.07 }\n    } ] }\n  ]\n  name \"item " +
         std::to_string(i) +
         "\"\n  boundingObject Box { size 0.07 0.07 0.07 }\n  physics Physics { mass 0.1 }\n"
         "  hidden linearVelocity_0 0 0 -0.0001\n  hidden angularVelocity_0 0.001 0 0\n}\n";
  }
  return w;
}

void BM_ImportWebots5MB(benchmark::State& state) {
  const std::string world = bigWorld(5u << 20);
  std::size_t objects = 0;
  for (auto _ : state) {
    const ab::WebotsImport in = ab::importWebotsWorld(world, "big.wbt");
    objects = in.world.items.size() + in.world.blocks.size() + in.unreachable.size();
    benchmark::DoNotOptimize(objects);
  }
  state.counters["MB"] = static_cast<double>(world.size()) / (1 << 20);
  state.counters["objects"] = static_cast<double>(objects);
}
BENCHMARK(BM_ImportWebots5MB)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
