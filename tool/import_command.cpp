// `aislebench import-webots WORLD.wbt [-o SCENARIO.yaml]`: converts a Webots world into a
// scenario file (stdout without -o) and says on stderr what it skipped or left out.
#include <filesystem>
#include <iostream>
#include <memory>

#include "batch/results/file_io.hpp"
#include "sim/scenario/load.hpp"
#include "tool/commands.hpp"
#include "webots/importer/webots_import.hpp"
#include "webots/importer/webots_yaml.hpp"

namespace ab::cli {
namespace {

int importWebots(const std::string& world_path, const std::string& output) {
  const std::string text = readTextFile(world_path);
  const WebotsImport imported = importWebotsWorld(text, world_path);
  const std::string name = std::filesystem::path(world_path).stem().string();
  const std::string yaml = webotsScenarioYaml(imported, name, world_path);
  // The file must load as it will be used; a failure here is the importer's bug, not the user's.
  (void)loadScenarioText(yaml, output.empty() ? "<import-webots output>" : output);

  if (output.empty())
    std::cout << yaml;
  else
    writeFileAtomically(output, yaml);
  const World& w = imported.world;
  std::cerr << "aislebench: imported " << world_path << ": " << w.walls.size() << " walls, "
            << w.shelves.size() << " shelf units, " << w.tables.size() << " tables/obstacles, "
            << w.blocks.size() << " target blocks, " << w.items.size() << " items";
  int skipped = 0;
  std::string by_type;
  for (const auto& [type, count] : imported.skipped) {
    skipped += count;
    by_type += (by_type.empty() ? "" : ", ") + type + " x" + std::to_string(count);
  }
  std::cerr << "; skipped " << skipped << " nodes" << (by_type.empty() ? "" : " (" + by_type + ")");
  if (!imported.unreachable.empty())
    std::cerr << "; " << imported.unreachable.size()
              << " unreachable targets left out (listed in the file's header)";
  if (!imported.has_robot) std::cerr << "; no robot found (default start pose)";
  std::cerr << "\n";
  return kExitOk;
}

}  // namespace

Command addImportCommand(CLI::App& app, const Context&) {
  struct Args {
    std::string world;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "import-webots", "Convert a Webots world (.wbt, R2022b/R2023) into a scenario YAML file");
  sub->add_option("world", args->world, "Webots world file")->required();
  sub->add_option("-o,--output", args->output, "Scenario file to write (default: stdout)");
  return {sub, [args] { return importWebots(args->world, args->output); }};
}

}  // namespace ab::cli
