// `aislebench run`'s options; see run_args.hpp.
#include "tool/cli_checks.hpp"
#include "tool/run_args.hpp"

namespace ab::cli {

void addRunOptions(CLI::App& app, RunArgs& args) {
  CLI::App* sub = &app;
  sub->add_option("scenario", args.scenario,
                  "Scenario YAML file, or a name 'aislebench list scenarios' prints (default: the "
                  "built-in grocery store)");
  args.episodes_opt = sub->add_option("-n,--episodes", args.episodes,
                                      "Episodes per configuration (overrides the file)")
                          ->check(atLeast(1));
  args.seed_opt = sub->add_option("--seed", args.seed,
                                  "Scenario seed (overrides the file); episode seeds derive "
                                  "from it")
                      ->type_name("UINT64");
  args.jobs_opt =
      sub->add_option(
             "-j,--jobs", args.jobs,
             "Workers (threads, or processes when isolated; default: the number of cores); "
             "results do "
             "not depend on it")
          ->check(atLeast(1));
  args.shard_opt = sub->add_option("--shard", args.shard,
                                   "Run only shard K of N (rows whose index % N == K-1); "
                                   "join shards with 'aislebench merge'")
                       ->type_name("K/N");
  sub->add_option("-o,--output", args.output,
                  "Result CSV; beside it the manifest OUT.csv.json and OUT.csv.timing.json")
      ->capture_default_str();
  // One value per --set, so a following positional is never taken for another override.
  sub->add_option("--set", args.sets,
                  "Override a scenario key, e.g. --set robot.sway.enabled=false ('aislebench list "
                  "keys' lists every key)")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  sub->add_option("--plugin", args.plugins,
                  "Load a component plugin (a shared library built against aislebench::robot); "
                  "repeatable. Its components are then named in the scenario like built-ins")
      ->type_name("LIB.so");
  sub->add_option("--trace", args.trace_dir,
                  "Write TUM trajectories (truth, odometry) and events per episode to DIR")
      ->type_name("DIR");
  sub->add_option("--ompl-log", args.ompl_log,
                  "Write every plan of the batch as OMPL benchmark log runs to FILE (for "
                  "ompl_benchmark_statistics.py and Planner Arena)")
      ->type_name("FILE");
  args.episode_opt = sub->add_option("--episode", args.episode,
                                     "Run only episode K (0-based, as in the CSV) of every "
                                     "config; its rows equal the full batch's")
                         ->check(atLeast(0));
  sub->add_flag("--check-determinism", args.check_determinism,
                "Run every episode a second time (other workers, reverse order) and exit 1 "
                "naming the first episode and column that differ");
  sub->add_option("--controller", args.controller,
                  "Run this Webots controller (NAME.py, or an executable built against "
                  "libController) unchanged as the robot's program: one process per episode, in "
                  "lockstep with it")
      ->type_name("FILE");
  sub->add_option("--controller-args", args.controller_args,
                  "Arguments handed to the controller (the values up to the next option)")
      ->type_name("ARG...");
  args.step_wall_limit_opt =
      sub->add_option("--step-wall-limit", args.step_wall_limit_s,
                      "Wall seconds a controller may take between two steps before its episode "
                      "ends with an error (default 60)")
          ->check(CLI::PositiveNumber);
  sub->add_option("--keep-logs", args.keep_logs,
                  "Keep each episode's controller output (c<config>_e<episode>.log) and display "
                  "image (.png) in DIR")
      ->type_name("DIR");
  sub->add_flag("--isolate", args.isolate,
                "Run the episodes in worker processes, so a crash, hang or memory overrun in "
                "user code costs its episode an error row, not the batch (the default whenever "
                "a plugin, a .py file or a Webots controller is loaded)")
      ->excludes(sub->add_flag("--no-isolate", args.no_isolate,
                               "Run the episodes in this process's threads even with user code "
                               "loaded"));
  args.wall_limit_opt =
      sub->add_option("--episode-wall-limit", args.episode_wall_limit_s,
                      "Isolated runs: kill an episode's worker after this many wall-clock "
                      "seconds, its row an error (default: 60 + sim.max_time_s, i.e. the "
                      "mission at real time). Without isolation nothing can stop a running "
                      "call, and no limit applies")
          ->type_name("SECONDS")
          ->check(CLI::PositiveNumber);
  args.worker_memory_opt =
      sub->add_option("--worker-memory", args.worker_memory_mib,
                      "Isolated runs: the memory (heap and private mappings) one worker may "
                      "allocate, in MiB; past it the episode is an error row (default: 80 % of "
                      "physical memory shared among the workers, at least 512)")
          ->type_name("MIB")
          ->check(CLI::PositiveNumber);
  sub->add_option("--isolated-worker", args.isolated_worker)->group("");
  sub->add_flag("--resume", args.resume,
                "Continue an interrupted run of the same command from OUT.csv.journal: only "
                "the missing rows run, and the CSV equals an uninterrupted run's");
}

}  // namespace ab::cli
