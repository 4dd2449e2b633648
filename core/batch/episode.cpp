// One episode: the control loop between the simulated robot and its software (the scenario's
// RobotProgram), the mission protocol (the reference project's waypoint route, UMBmark's
// squares, the autonomous mission) and the scoring; see episode.hpp.
#include "core/batch/episode.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/arm/arm_model.hpp"
#include "core/batch/episode_scoring.hpp"
#include "core/batch/episode_world.hpp"
#include "core/batch/mission_scoring.hpp"
#include "core/batch/reach_analysis.hpp"
#include "core/batch/robot_knowledge_builder.hpp"
#include "core/score/metrics.hpp"
#include "core/stack/plan_queries.hpp"
#include "core/stack/robot_stack.hpp"

namespace ab {
namespace {

class EpisodeLoop {
 public:
  EpisodeLoop(const Scenario& scenario, const EpisodeSetup& setup, ArmHold hold,
              bool keep_trace, WorkerResources* resources, const std::string& label)
      : scenario_(scenario),
        arm_(tiagoSteelArm()),
        world_(scenario, setup, arm_, armHoldCommand(scenario.arm, hold),
               cameraRenderer(setup.robot.camera, resources)),
        knowledge_(robotKnowledge(scenario)),
        random_(setup.seed),
        program_(makeProgram(scenario, knowledge_, random_, keep_trace, label)),
        keep_trace_(keep_trace) {
    const double ratio = scenario.sim.control_step_s / scenario.sim.physics_step_s;
    substeps_ = static_cast<int>(std::lround(ratio));
  }

  // One run of the program from where the robot is; `route` (odometry frame) is the mission's
  // nominal route, scored against (none for the autonomous mission). False when time ran out.
  bool drive(const RunStart& start, const std::vector<RoutePoint>& route, RunTrajectories& run) {
    const Pose2 true_start = world_.base().truth().pose;
    run.route_world.emplace_back(true_start.x_m, true_start.y_m);
    for (const RoutePoint& p : route) {
      const Pose2 w = true_start.compose({p.at.x_m, p.at.y_m, 0.0});
      run.route_world.emplace_back(w.x_m, w.y_m);
    }
    guarded([&] { program_->begin(world_, start); });
    Pose2 last = true_start;
    bool finished = false;
    for (;;) {
      if (world_.time_s() >= scenario_.sim.max_time_s - 1e-9) break;
      sink_.events().clear();
      const int frames_before = framesSeen();
      guarded([&] { program_->step(world_, sink_); });
      const RobotCommand cmd = checked(sink_.take());
      if (framesSeen() != frames_before) scoreFrame();
      record(true_start, run);
      for (const std::string& e : sink_.events()) addEvent(e);
      if (program_->finished()) {
        finished = true;
        break;
      }
      world_.command(cmd);
      const int in_basket = world_.armTruth().blocksInBasket();
      const int collisions = world_.base().collisions();
      const int arm_collisions = world_.armTruth().collisions();
      for (int k = 0; k < substeps_; ++k) {
        world_.step();
        const Pose2 now = world_.base().truth().pose;
        if (!std::isfinite(now.x_m) || !std::isfinite(now.y_m) || !std::isfinite(now.yaw_rad))
          throw std::runtime_error("non-finite robot pose at t=" + std::to_string(world_.time_s()));
        distance_m_ += std::hypot(now.x_m - last.x_m, now.y_m - last.y_m);
        last = now;
      }
      if (world_.base().collisions() > collisions) {
        const Pose2 at = world_.base().truth().pose;
        char text[80];
        std::snprintf(text, sizeof text, "base collision at (%.3f, %.3f, %.3f)", at.x_m, at.y_m,
                      at.yaw_rad);
        addEvent(text);
      }
      if (world_.armTruth().collisions() > arm_collisions)
        addEvent("arm collision: " + world_.armTruth().lastCollisionLink());
      if (world_.armTruth().blocksInBasket() > in_basket) {
        last_block_s_ = world_.time_s();
        addEvent("block in basket");
      }
      const std::vector<GraspOutcome>& outcomes = world_.armTruth().graspOutcomes();
      for (; outcomes_seen_ < outcomes.size(); ++outcomes_seen_) {
        const GraspOutcome& g = outcomes[outcomes_seen_];
        char text[96];
        std::snprintf(text, sizeof text, "grasp outcome %s: block %d, %.4f m from the grasp point",
                      g.reason.c_str(), g.block, g.miss_m);
        addEvent(g.reason == "collision"
                     ? text + std::string(" (") + world_.armTruth().lastCollisionLink() + ")"
                     : std::string(text));
      }
    }
    run.odometry_end = program_->odometryPose();
    run.truth_end = true_start.between(world_.base().truth().pose);
    // The autonomous mission's route is the paths it planned and drove (world frame).
    if (AutonomousMission* m = stack() ? stack()->autonomous() : nullptr)
      for (const Eigen::Vector2d& p : m->drivenPaths()) run.route_world.emplace_back(p.x(), p.y());
    return finished;
  }

  void addEvent(const std::string& what) {
    if (!keep_trace_) return;
    char t[32];
    std::snprintf(t, sizeof t, "%.3f ", world_.time_s());
    trace_.events.push_back(t + what);
  }

  EpisodeWorld& world() { return world_; }
  RobotProgram& program() { return *program_; }
  // The built-in stack when it is the program (its vision, map and plans are scored).
  RobotStack* stack() { return program_->builtinStack(); }
  double distance_m() const { return distance_m_; }
  double lastBlock_s() const { return last_block_s_; }
  const DetectionTotals& detections() const { return detections_; }
  // The stack's world-frame belief at every control step of every run (as run.truth is kept).
  const std::vector<Pose2>& beliefWorld() const { return belief_world_; }
  EpisodeTrace& trace() { return trace_; }

 private:
  static std::unique_ptr<RobotProgram> makeProgram(const Scenario& scenario,
                                                   const RobotKnowledge& knowledge,
                                                   const RandomStreams& random, bool keep_trace,
                                                   const std::string& label) {
    const Components& components = *scenario.components;
    return components.programs.make("robot program", scenario.program.name,
                                    {knowledge, scenario.program.params, components, random,
                                     keep_trace, scenario.program.log_dir, label});
  }

  // Runs a call into the program; what it throws names the program in the episode's error.
  template <class Call>
  void guarded(const Call& call) {
    try {
      call();
    } catch (const std::exception& e) {
      const std::string what = e.what();
      const std::string name = "robot program '" + scenario_.program.name + "'";
      throw std::runtime_error(what.rfind(name, 0) == 0 ? what : name + ": " + what);
    }
  }

  // A non-finite wheel set-point would poison the physics: the program's error, named.
  const RobotCommand& checked(const RobotCommand& cmd) const {
    if (!std::isfinite(cmd.wheels.left_rad_s) || !std::isfinite(cmd.wheels.right_rad_s))
      throw std::runtime_error("robot program '" + scenario_.program.name +
                               "' commanded a non-finite wheel speed");
    return cmd;
  }

  static CameraRenderer* cameraRenderer(const CameraParams& camera, WorkerResources* resources) {
    if (!camera.enabled) return nullptr;
    if (!resources) throw std::logic_error("the camera needs a worker's renderer");
    return &resources->renderer(camera.width_px, camera.height_px);
  }

  int framesSeen() {
    const BlockPerception* p = stack() ? stack()->perception() : nullptr;
    return p ? p->frames() : 0;
  }

  // The stack's blobs in the frame it just saw against the blocks visible in that frame.
  void scoreFrame() {
    std::vector<ImageDetection> found;
    for (const Blob& b : stack()->perception()->lastBlobs()) found.push_back({b.u_px, b.v_px});
    detections_.add(matchDetections(world_.frameTruth(), found));
  }

  void record(const Pose2& true_start, RunTrajectories& run) {
    const double t = world_.time_s();
    const StampedPose2 truth{t, world_.base().truth().pose};
    const StampedPose2 odom{t, true_start.compose(program_->odometryPose())};
    run.truth.push_back(truth);
    run.odometry_world.push_back(odom);
    belief_world_.push_back(program_->worldPose());
    if (keep_trace_) {
      trace_.truth.push_back(truth);
      trace_.odometry.push_back(odom);
      recordReplayFrame(trace_.replay, world_, *program_);
    }
  }

  const Scenario& scenario_;
  ArmModel arm_;
  EpisodeWorld world_;
  RobotKnowledge knowledge_;  // what the robot is told; the program keeps a reference
  RandomStreams random_;      // the robot software's random numbers
  std::unique_ptr<RobotProgram> program_;
  CommandSink sink_;
  bool keep_trace_;
  int substeps_ = 2;
  double distance_m_ = 0.0;
  double last_block_s_ = -1.0;
  std::size_t outcomes_seen_ = 0;
  DetectionTotals detections_;
  std::vector<Pose2> belief_world_;
  EpisodeTrace trace_;
};

void setMetric(EpisodeRow& row, std::string_view name, double value) {
  const int i = metricIndex(name);
  if (i < 0) throw std::logic_error("unknown metric " + std::string(name));
  row.metrics[static_cast<std::size_t>(i)] = value;
}

void fill(EpisodeRow& row, const MetricValues& values) {
  for (const auto& [name, value] : values) setMetric(row, name, value);
}

EpisodeOutput episode(const Scenario& scenario, int config_index, int episode_index,
                      bool keep_trace, WorkerResources* resources,
                      const TraceOptions& trace_options) {
  EpisodeOutput out;
  EpisodeRow& row = out.row;
  row.config = config_index;
  row.episode = episode_index;
  row.seed = deriveEpisodeSeed(scenario.seed, static_cast<std::uint64_t>(config_index),
                               static_cast<std::uint64_t>(episode_index));
  row.metrics.assign(metricRegistry().size(), std::numeric_limits<double>::quiet_NaN());
  try {
    const EpisodeSetup setup = drawEpisodeSetup(scenario, row.seed);
    const std::unique_ptr<Mission> mission = makeMission(scenario.mission, *scenario.components);
    const MissionProtocol protocol = mission->protocol();
    // Planner-only studies: no world, no driving; only the plan columns are measured (the others
    // stay NaN, written empty like any column an episode does not measure).
    if (protocol.planner_study) {
      const Pose2& start = setup.robot.start;
      const RandomStreams random(setup.seed);
      PlanQueriesResult q =
          runPlanQueries(robotKnowledge(scenario), {start.x_m, start.y_m}, random.seed("planner"),
                         random.seed("plan_queries"), keep_trace, *scenario.components);
      fill(row, planScores(q.quality));
      if (keep_trace) out.trace.plans = std::move(q.plans);
      row.status = EpisodeStatus::Ok;
      return out;
    }
    // Without a worker's resources (a single episode, a test) the episode makes its own.
    std::optional<WorkerResources> own;
    if (!resources) resources = &own.emplace();
    const std::string episode_label =
        "c" + std::to_string(config_index) + "_e" + std::to_string(episode_index);
    EpisodeLoop loop(scenario, setup, protocol.hold, keep_trace, resources, episode_label);
    loop.trace().replay.keep_camera = keep_trace && trace_options.camera_frames;
    EpisodeScoreInput in;
    std::vector<RunTrajectories>& runs = in.runs;
    bool finished = true;
    int reached = 0;
    // The mission's runs; a mission that puts the robot back on its mark before each run (as
    // UMBmark's experimenter does) has every run start from the episode's true start.
    const Pose2 mark = setup.robot.start;
    for (int k = 0; k < protocol.runs && finished; ++k) {
      const RunStart run{k, protocol.runs};
      if (protocol.back_to_mark) loop.world().base().placeRobot(mark);
      const std::string label = mission->runLabel(run);
      if (!label.empty()) loop.addEvent(label);
      runs.emplace_back();
      finished = loop.drive(run, mission->route(run), runs.back());
      const int n = loop.program().waypointsReached();
      reached = n < 0 || reached < 0 ? -1 : reached + n;
    }

    in.sim_time_s = loop.world().base().time_s();
    in.distance_m = loop.distance_m();
    in.collisions = loop.world().base().collisions();
    in.waypoints_reached = reached;
    in.lidar_min_range_m = loop.world().lidarMinRange_m();
    in.square = protocol.umbmark_scores;
    in.square_side_m = scenario.mission.square.side_m;
    in.runs_per_direction = scenario.mission.square.runs_per_direction;
    in.nominal_track_m = scenario.odometry.track_m;
    in.score = &scenario.score;
    fill(row, scoreEpisode(in).values);
    if (reached < 0)  // the program does not say: not measured
      setMetric(row, "waypoints_reached", std::numeric_limits<double>::quiet_NaN());
    if (!protocol.umbmark_scores) {
      const World& store = loop.world().store();
      const ReachOptions reach = reachOptions(scenario);
      const int reachable = resources->reachable(reachKey(store, reach), [&] {
        return countReachable(analyseReach(store, tiagoSteelArm(), reach));
      });
      fill(row, graspScores(loop.world().armTruth(), static_cast<int>(store.blocks.size()),
                            reachable, loop.lastBlock_s()));
      RobotStack* stack = loop.stack();
      if (const BlockPerception* p = stack ? stack->perception() : nullptr)
        fill(row, visionScores(loop.detections(), store.blocks, p->map()));
      std::vector<Pose2> truth;  // every run's, as the belief is kept
      for (const RunTrajectories& r : runs)
        for (const StampedPose2& p : r.truth) truth.push_back(p.pose);
      fill(row, localizationScores(truth, loop.beliefWorld()));
      if (const OccupancyGrid* map = stack ? stack->model().map() : nullptr) {
        fill(row, mapScores(store, *map, setup.robot.start));
        if (keep_trace) loop.trace().built_map = map->cellMap();
      }
      if (AutonomousMission* m = stack ? stack->autonomous() : nullptr) {
        fill(row, planScores(m->planner().quality()));
        if (keep_trace) {
          loop.trace().plans = std::move(m->planner().plans());
          loop.trace().exploration_goals_m = m->explorationGoals();
        }
      }
    }
    row.status = finished ? EpisodeStatus::Ok : EpisodeStatus::Timeout;
    if (!finished) row.message = "mission unfinished at sim.max_time_s";
    // A program that ended badly (its controller crashed, say) is scored as far as it got.
    if (std::string failure = loop.program().failure(); !failure.empty()) {
      row.status = EpisodeStatus::Error;
      row.message = std::move(failure);
    }
    if (keep_trace) out.trace = std::move(loop.trace());
  } catch (const std::exception& e) {
    row.status = EpisodeStatus::Error;
    row.message = e.what();
  }
  return out;
}

}  // namespace

EpisodeOutput runEpisode(const Scenario& scenario, int config_index, int episode_index,
                         bool keep_trace, WorkerResources* resources) {
  return episode(scenario, config_index, episode_index, keep_trace, resources, {});
}

EpisodeOutput runTracedEpisode(const Scenario& scenario, int config_index, int episode_index,
                               const TraceOptions& options) {
  return episode(scenario, config_index, episode_index, true, nullptr, options);
}

}  // namespace ab
