// One episode: builds the simulated world and the robot's software from the scenario, runs the
// control loop between them, and scores the stack's beliefs against ground truth.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "robot/geom/pose2.hpp"
#include "robot/mapping/cell_map.hpp"
#include "sim/episode/episode_row.hpp"
#include "sim/episode/replay_frames.hpp"
#include "sim/episode/worker_resources.hpp"
#include "sim/grading/plan_grading.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// What --trace writes: ground truth and odometry at each control step, and mission events;
// render also draws the map, plans and exploration goals.
struct EpisodeTrace {
  std::vector<StampedPose2> truth;
  std::vector<StampedPose2> odometry;  // in the world frame via the true start pose
  std::vector<std::string> events;     // "t_s event" lines
  std::optional<CellMap> built_map;    // the robot's map at the end (mapping on)
  std::vector<PlanTrace> plans;
  std::vector<Eigen::Vector2d> exploration_goals_m;  // in the order the explorer chose them
  ReplayRecording replay;  // lidar, arm, basket, map snapshots for report and replay
};

struct EpisodeOutput {
  EpisodeRow row;
  EpisodeTrace trace;  // filled only when asked for
};

// Never throws: a failure becomes row.status = Error with the message. `resources`: the calling
// worker's (nullptr: the episode makes its own).
// What a kept trace holds beyond trajectories, events, plans and replay frames.
struct TraceOptions {
  bool camera_frames = false;  // the head-camera frames the robot saw (ReplayRecording)
};

EpisodeOutput runEpisode(const Scenario& scenario, int config_index, int episode_index,
                         bool keep_trace, WorkerResources* resources = nullptr);

// runEpisode keeping the trace, with what `options` adds to it (a replay's camera frames).
EpisodeOutput runTracedEpisode(const Scenario& scenario, int config_index, int episode_index,
                               const TraceOptions& options);

class EpisodeWorld;
// Called on the episode's thread before every step of the program with the simulated world
// (its truth): an observer on the simulator's side, such as aislebench.Env's reward counters.
// The program itself only ever sees its sensor port.
using WorldObserver = std::function<void(EpisodeWorld&)>;

// runEpisode (no trace) with `before_step` watching the world.
EpisodeOutput runObservedEpisode(const Scenario& scenario, int config_index, int episode_index,
                                 const WorldObserver& before_step);

}  // namespace ab
