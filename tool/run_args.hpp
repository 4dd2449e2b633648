// `aislebench run`'s arguments and the options that fill them (run_options.cpp), apart from
// what the command does with them (run_command.cpp).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace ab::cli {

struct RunArgs {
  std::string scenario;  // empty = the built-in grocery store
  int episodes = 0;
  std::string seed;
  int jobs = 0;
  std::string shard;
  std::string output = "results.csv";
  std::vector<std::string> sets;
  std::vector<std::string> plugins;
  std::string trace_dir;
  std::string ompl_log;
  int episode = 0;
  bool resume = false;
  bool check_determinism = false;
  std::string controller;  // a Webots controller to run as the robot's program
  std::vector<std::string> controller_args;
  double step_wall_limit_s = 0.0;
  std::string keep_logs;  // where the controllers' logs and displays go
  bool isolate = false;
  bool no_isolate = false;
  double episode_wall_limit_s = 0.0;
  std::uint64_t worker_memory_mib = 0;
  std::string isolated_worker;  // hidden: this process is a worker of an isolated batch
  // Which options were given (CLI11 fills the values only then).
  CLI::Option* episodes_opt = nullptr;
  CLI::Option* seed_opt = nullptr;
  CLI::Option* jobs_opt = nullptr;
  CLI::Option* shard_opt = nullptr;
  CLI::Option* episode_opt = nullptr;
  CLI::Option* step_wall_limit_opt = nullptr;
  CLI::Option* wall_limit_opt = nullptr;
  CLI::Option* worker_memory_opt = nullptr;
};

// Declares run's options on `sub`, filling `args` (which must outlive the parse).
void addRunOptions(CLI::App& sub, RunArgs& args);

}  // namespace ab::cli
