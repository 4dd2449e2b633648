// `aislebench reach [SCENARIO] [--config K] [--episode K] [--set k=v]...`: for each target block
// of one episode's store, "reachable" (with a base pose and the torso lift that work) or why
// not: the joints at their limits, or the shelf part the arm hits. The count is the CSV's
// blocks_reachable.
#include <cstdio>
#include <iostream>
#include <memory>

#include "robot/api/input_error.hpp"
#include "sim/grading/reach_analysis.hpp"
#include "tool/command_scenario.hpp"
#include "tool/commands.hpp"

namespace ab::cli {

Command addReachCommand(CLI::App& app, const Context&) {
  struct Args {
    std::string scenario;
    int config = 0;
    int episode = 0;
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "reach",
      "For each target block: can the arm grasp it from some free base pose beside its shelf "
      "(joint limits, torso lift and shelf collisions considered), and if not, why not");
  sub->add_option("scenario", args->scenario,
                  "Scenario file or shipped name (default: the built-in store)");
  sub->add_option("--config", args->config, "Configuration index of a matrix scenario")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--episode", args->episode,
                  "Episode whose block layout to analyse (matters with randomize.blocks)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--set", args->sets, "Override a scenario key: a.b.c=value (repeatable)");
  return {sub, [args] {
            const CommandScenario loaded = loadCommandScenario({args->scenario, args->sets, {}});
            const ScenarioSet& set = loaded.set;
            const Scenario& sc = pickEpisode(set, args->config, args->episode);
            const std::uint64_t seed =
                deriveEpisodeSeed(sc.seed, static_cast<std::uint64_t>(args->config),
                                  static_cast<std::uint64_t>(args->episode));
            World world = sc.world;
            world.blocks = drawEpisodeSetup(sc, seed).blocks;
            const std::vector<BlockReach> reach =
                analyseReach(world, tiagoSteelArm(), reachOptions(sc));
            std::printf("Reach of %s, configuration %d, episode %d:\n", set.source.c_str(),
                        args->config, args->episode);
            for (std::size_t i = 0; i < reach.size(); ++i) {
              const Block& b = world.blocks[i];
              const BlockReach& r = reach[i];
              std::printf("  block %zu at (%.3f, %.3f, %.3f)%s%s: %s", i, b.center_m[0],
                          b.center_m[1], b.center_m[2], r.shelf.empty() ? "" : " on ",
                          r.shelf.c_str(), r.reason.c_str());
              if (r.base)
                std::printf(" (%.3f m deep; base at (%.2f, %.2f, yaw %.2f rad), torso %.3f m)",
                            r.depth_m, r.base->x_m, r.base->y_m, r.base->yaw_rad, r.q[0]);
              std::printf("\n");
            }
            std::printf("blocks_reachable %d of blocks_total %zu\n", countReachable(reach),
                        reach.size());
            return kExitOk;
          }};
}

}  // namespace ab::cli
