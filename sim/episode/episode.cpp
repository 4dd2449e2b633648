// One episode: the control loop between the simulated robot and its software (the scenario's
// RobotProgram), the mission protocol (the reference project's waypoint route, UMBmark's
// squares, the autonomous mission, a planner study) and the scoring of what the program
// reports (robot/api/robot_report.hpp) in the column groups the mission declares; see
// episode.hpp.
#include "sim/episode/episode.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "robot/arm/arm_model.hpp"
#include "robot/stack/robot_stack.hpp"
#include "sim/episode/episode_world.hpp"
#include "sim/episode/program_port.hpp"
#include "sim/episode/robot_knowledge_builder.hpp"
#include "sim/grading/episode_scoring.hpp"
#include "sim/grading/mission_scoring.hpp"
#include "sim/grading/plan_grading.hpp"
#include "sim/grading/reach_analysis.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

class EpisodeLoop {
 public:
  EpisodeLoop(const Scenario& scenario, const EpisodeSetup& setup, ArmHold hold, bool keep_trace,
              WorkerResources* resources, const WorldObserver* observer, const std::string& label)
      : scenario_(scenario),
        observer_(observer),
        arm_(tiagoSteelArm()),
        world_(scenario, setup, arm_, armHoldCommand(scenario.arm, hold),
               cameraRenderer(setup.robot.camera, resources)),
        knowledge_(robotKnowledge(scenario)),
        settings_(std::make_shared<const StackSettings>(stackSettings(scenario))),
        program_params_(programParams(scenario, settings_)),
        random_(setup.seed),
        port_(world_),
        program_(makeProgram(scenario, knowledge_, program_params_, random_, keep_trace, label)),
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
    guarded([&] { program_->begin(port_, start); });
    Pose2 last = true_start;
    bool finished = false;
    // Until the program gives up (asked after begin() and after every step).
    for (failed(); failure_.empty();) {
      if (world_.time_s() >= scenario_.sim.max_time_s - 1e-9) break;
      sink_.events().clear();
      if (observer_) (*observer_)(world_);
      guarded([&] { program_->step(port_, sink_); });
      const RobotCommand cmd = checked(sink_.take());
      report_ = {};
      guarded([&] { program_->report(report_); });
      if (report_.detections) scoreFrame(*report_.detections);
      record(true_start, run);
      for (const std::string& e : sink_.events()) addEvent(e);
      if (failed()) break;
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
    // The run's end as the program reports it.
    StepReport end;
    guarded([&] { program_->report(end); });
    run.odometry_end = end.odometry_pose.value_or(Pose2{kNaN, kNaN, kNaN});
    run.truth_end = true_start.between(world_.base().truth().pose);
    waypoints_reached_ = end.waypoints_reached.value_or(-1);
    beliefs_ = {};
    guarded([&] { program_->reportBeliefs(beliefs_); });
    // A program that chooses its own route (the autonomous mission's planned paths, world
    // frame) is scored against it.
    for (const Eigen::Vector2d& p : beliefs_.driven_route_m)
      run.route_world.emplace_back(p.x(), p.y());
    return finished;
  }

  void addEvent(const std::string& what) {
    if (!keep_trace_) return;
    char t[32];
    std::snprintf(t, sizeof t, "%.3f ", world_.time_s());
    trace_.events.push_back(t + what);
  }

  EpisodeWorld& world() { return world_; }
  const RobotKnowledge& knowledge() const { return knowledge_; }
  const StackSettings& settings() const { return *settings_; }
  double distance_m() const { return distance_m_; }
  double lastBlock_s() const { return last_block_s_; }
  // What the program reported: its detections matched per frame (and whether it reported any),
  // its world-frame pose at every control step of every run (as run.truth is kept; empty
  // unless it reported one at every step), its waypoints reached in the last run (-1: not
  // said) and its beliefs when the last run ended.
  const DetectionTotals& detections() const { return detections_; }
  bool detectionsReported() const { return detections_reported_; }
  const std::vector<Pose2>& beliefWorld() const { return belief_world_; }
  int waypointsReached() const { return waypoints_reached_; }
  const BeliefReport& beliefs() const { return beliefs_; }
  // "robot program '<name>': <message>" once the program has given up (RobotProgram::failure).
  const std::string& failure() const { return failure_; }
  EpisodeTrace& trace() { return trace_; }

 private:
  static std::unique_ptr<RobotProgram> makeProgram(const Scenario& scenario,
                                                   const RobotKnowledge& knowledge,
                                                   const ComponentParams& params,
                                                   const RandomStreams& random, bool keep_trace,
                                                   const std::string& label) {
    const Components& components = *scenario.components;
    return components.programs.make(
        "robot program", scenario.program.name,
        {knowledge, params, components, random, keep_trace, scenario.program.log_dir, label});
  }

  std::string programName() const { return "robot program '" + scenario_.program.name + "'"; }

  // Whether the program has given up; its message is kept, named.
  bool failed() {
    std::string what;
    guarded([&] { what = program_->failure(); });
    if (!what.empty() && failure_.empty()) failure_ = programName() + ": " + what;
    return !failure_.empty();
  }

  // Runs a call into the program; what it throws names the program in the episode's error.
  template <class Call>
  void guarded(const Call& call) {
    try {
      call();
    } catch (const std::exception& e) {
      const std::string what = e.what();
      const std::string name = programName();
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

  // The program's detections in a frame against the blocks visible in it: only the last frame
  // its camera gave it has its truth kept.
  void scoreFrame(const FrameDetections& frame) {
    const CameraImage* seen = world_.lastCameraFrame();
    if (!seen || seen->t_s != frame.t_s)
      throw std::runtime_error(programName() +
                               " reported detections of a frame at t=" + std::to_string(frame.t_s) +
                               " s, not of the last frame its camera gave it");
    std::vector<ImageDetection> found;
    for (const PixelDetection& d : frame.found) found.push_back({d.u_px, d.v_px});
    detections_.add(matchDetections(world_.frameTruth(), found));
    detections_reported_ = true;
  }

  void record(const Pose2& true_start, RunTrajectories& run) {
    const double t = world_.time_s();
    const StampedPose2 truth{t, world_.base().truth().pose};
    const StampedPose2 odom{t, report_.odometry_pose ? true_start.compose(*report_.odometry_pose)
                                                     : Pose2{kNaN, kNaN, kNaN}};
    if (report_.odometry_pose) {
      if (run.odometry_from == RunTrajectories::kNeverReported)
        run.odometry_from = run.truth.size();
    } else if (run.odometry_from != RunTrajectories::kNeverReported) {
      run.odometry_reported = false;  // it stopped telling its pose
    }
    run.truth.push_back(truth);
    run.odometry_world.push_back(odom);
    if (report_.world_pose && world_pose_reported_) {
      belief_world_.push_back(*report_.world_pose);
    } else {
      world_pose_reported_ = false;
      belief_world_.clear();
    }
    if (keep_trace_) {
      trace_.truth.push_back(truth);
      trace_.odometry.push_back(odom);
      recordReplayFrame(trace_.replay, world_, report_, *program_);
    }
  }

  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  const Scenario& scenario_;
  const WorldObserver* observer_;  // may be nullptr
  ArmModel arm_;
  EpisodeWorld world_;
  RobotKnowledge knowledge_;  // what the robot is told; the program keeps a reference
  std::shared_ptr<const StackSettings> settings_;  // the built-in stack's tuning
  ComponentParams program_params_;  // program.params and settings_: the program may keep them
  RandomStreams random_;            // the robot software's random numbers
  ProgramPort port_;          // the program's sensors: the world's readings, not the world
  std::unique_ptr<RobotProgram> program_;
  CommandSink sink_;
  StepReport report_;  // the program's report after the current step
  bool keep_trace_;
  int substeps_ = 2;
  double distance_m_ = 0.0;
  double last_block_s_ = -1.0;
  std::size_t outcomes_seen_ = 0;
  DetectionTotals detections_;
  bool detections_reported_ = false;
  std::vector<Pose2> belief_world_;
  bool world_pose_reported_ = true;
  int waypoints_reached_ = -1;
  BeliefReport beliefs_;
  std::string failure_;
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
                      const TraceOptions& trace_options, const WorldObserver* observer) {
  EpisodeOutput out;
  EpisodeRow& row = out.row;
  row.config = config_index;
  row.episode = episode_index;
  row.seed = deriveEpisodeSeed(scenario.seed, static_cast<std::uint64_t>(config_index),
                               static_cast<std::uint64_t>(episode_index));
  row.metrics.assign(metricRegistry().size(), std::numeric_limits<double>::quiet_NaN());
  try {
    const std::unique_ptr<Mission> mission = makeMission(scenario.mission, *scenario.components);
    const MissionProtocol protocol = mission->protocol();
    EpisodeSetup setup = drawEpisodeSetup(scenario, row.seed);
    if (!protocol.camera_frames) setup.robot.camera.enabled = false;  // nothing to render
    const MissionScores& scores = protocol.scores;
    // Without a worker's resources (a single episode, a test) the episode makes its own.
    std::optional<WorkerResources> own;
    if (!resources) resources = &own.emplace();
    const std::string episode_label =
        "c" + std::to_string(config_index) + "_e" + std::to_string(episode_index);
    EpisodeLoop loop(scenario, setup, protocol.hold, keep_trace, resources, observer,
                     episode_label);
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
      const int n = loop.waypointsReached();
      reached = n < 0 || reached < 0 ? -1 : reached + n;
    }

    if (scores.trajectory) {
      in.sim_time_s = loop.world().base().time_s();
      in.distance_m = loop.distance_m();
      in.collisions = loop.world().base().collisions();
      in.waypoints_reached = reached;
      in.lidar_min_range_m = loop.world().lidarMinRange_m();
      in.square = scores.umbmark;
      in.square_side_m = scenario.mission.square.side_m;
      in.runs_per_direction = scenario.mission.square.runs_per_direction;
      in.nominal_track_m = scenario.odometry.track_m;
      in.score = &scenario.score;
      fill(row, scoreEpisode(in).values);
      if (reached < 0)  // the program does not say: not measured
        setMetric(row, "waypoints_reached", std::numeric_limits<double>::quiet_NaN());
    }
    const BeliefReport& beliefs = loop.beliefs();
    if (scores.store) {
      const World& store = loop.world().store();
      const ReachOptions reach = reachOptions(scenario);
      const int reachable = resources->reachable(reachKey(store, reach), [&] {
        return countReachable(analyseReach(store, tiagoSteelArm(), reach));
      });
      fill(row, graspScores(loop.world().armTruth(), static_cast<int>(store.blocks.size()),
                            reachable, loop.lastBlock_s()));
      if (beliefs.blocks || loop.detectionsReported())
        fill(row, detectionScores(loop.detections()));
      if (beliefs.blocks) fill(row, blockMapScores(store.blocks, *beliefs.blocks));
      std::vector<Pose2> truth;  // every run's, as the belief is kept
      for (const RunTrajectories& r : runs)
        for (const StampedPose2& p : r.truth) truth.push_back(p.pose);
      if (loop.beliefWorld().size() == truth.size())
        fill(row, localizationScores(truth, loop.beliefWorld()));
      if (beliefs.map) {
        fill(row, mapScores(store, *beliefs.map, setup.robot.start));
        if (keep_trace) loop.trace().built_map = *beliefs.map;
      }
    }
    // Plans are scored whenever the program reports them (the pick mission, a planner study).
    if (beliefs.plans) {
      GradedPlans graded =
          gradePlans(loop.knowledge(), loop.settings(), *beliefs.plans, keep_trace);
      fill(row, planScores(graded.quality));
      if (keep_trace) loop.trace().plans = std::move(graded.traces);
    }
    if (keep_trace) loop.trace().exploration_goals_m = beliefs.exploration_goals_m;
    row.status = finished ? EpisodeStatus::Ok : EpisodeStatus::Timeout;
    if (!finished) row.message = "mission unfinished at sim.max_time_s";
    // A program that gave up (its controller crashed, say): an error row that keeps the scores
    // of what it did.
    if (!loop.failure().empty()) {
      row.status = EpisodeStatus::Error;
      row.message = loop.failure();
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
  return episode(scenario, config_index, episode_index, keep_trace, resources, {}, nullptr);
}

EpisodeOutput runTracedEpisode(const Scenario& scenario, int config_index, int episode_index,
                               const TraceOptions& options) {
  return episode(scenario, config_index, episode_index, true, nullptr, options, nullptr);
}

EpisodeOutput runObservedEpisode(const Scenario& scenario, int config_index, int episode_index,
                                 const WorldObserver& before_step) {
  return episode(scenario, config_index, episode_index, false, nullptr, {}, &before_step);
}

}  // namespace ab
