// One episode: the control loop between the simulated robot and its software, the mission
// protocol (the seed's waypoint route, or UMBmark's squares) and the scoring; see episode.hpp.
#include "core/batch/episode.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/batch/episode_scoring.hpp"
#include "core/score/metrics.hpp"
#include "core/sim/sim_world.hpp"
#include "core/stack/robot_stack.hpp"

namespace ab {
namespace {

class EpisodeLoop {
 public:
  EpisodeLoop(const Scenario& scenario, const EpisodeSetup& setup, bool keep_trace)
      : scenario_(scenario), sim_(scenario, setup), stack_(scenario), keep_trace_(keep_trace) {
    const double ratio = scenario.sim.control_step_s / scenario.sim.physics_step_s;
    substeps_ = static_cast<int>(std::lround(ratio));
  }

  // Drives `route` (odometry frame) from where the robot is; false when time ran out.
  bool drive(std::vector<RoutePoint> route, RunTrajectories& run) {
    const Pose2 true_start = sim_.truth().pose;
    run.route_world.emplace_back(true_start.x_m, true_start.y_m);
    for (const RoutePoint& p : route) {
      const Pose2 w = true_start.compose({p.at.x_m, p.at.y_m, 0.0});
      run.route_world.emplace_back(w.x_m, w.y_m);
    }
    stack_.startRoute(sim_, std::move(route));
    Pose2 last = true_start;
    bool finished = false;
    for (;;) {
      if (sim_.time_s() >= scenario_.sim.max_time_s - 1e-9) break;
      std::string event;
      const WheelCommand cmd = stack_.step(sim_, &event);
      record(true_start, run);
      if (!event.empty()) addEvent(event);
      if (stack_.routeDone()) {
        finished = true;
        break;
      }
      sim_.command(cmd);
      for (int k = 0; k < substeps_; ++k) {
        sim_.step();
        const Pose2 now = sim_.truth().pose;
        if (!std::isfinite(now.x_m) || !std::isfinite(now.y_m) || !std::isfinite(now.yaw_rad))
          throw std::runtime_error("non-finite robot pose at t=" + std::to_string(sim_.time_s()));
        distance_m_ += std::hypot(now.x_m - last.x_m, now.y_m - last.y_m);
        last = now;
      }
    }
    run.odometry_end = stack_.odometryPose();
    run.truth_end = true_start.between(sim_.truth().pose);
    return finished;
  }

  void addEvent(const std::string& what) {
    if (!keep_trace_) return;
    char t[32];
    std::snprintf(t, sizeof t, "%.3f ", sim_.time_s());
    trace_.events.push_back(t + what);
  }

  SimWorld& sim() { return sim_; }
  RobotStack& stack() { return stack_; }
  double distance_m() const { return distance_m_; }
  EpisodeTrace& trace() { return trace_; }

 private:
  void record(const Pose2& true_start, RunTrajectories& run) {
    const double t = sim_.time_s();
    const StampedPose2 truth{t, sim_.truth().pose};
    const StampedPose2 odom{t, true_start.compose(stack_.odometryPose())};
    run.truth.push_back(truth);
    run.odometry_world.push_back(odom);
    if (keep_trace_) {
      trace_.truth.push_back(truth);
      trace_.odometry.push_back(odom);
    }
  }

  const Scenario& scenario_;
  SimWorld sim_;
  RobotStack stack_;
  bool keep_trace_;
  int substeps_ = 2;
  double distance_m_ = 0.0;
  EpisodeTrace trace_;
};

void setMetric(EpisodeRow& row, std::string_view name, double value) {
  const int i = metricIndex(name);
  if (i < 0) throw std::logic_error("unknown metric " + std::string(name));
  row.metrics[static_cast<std::size_t>(i)] = value;
}

void fill(EpisodeRow& row, const EpisodeScores& s) {
  for (const auto& [name, value] : s.values) setMetric(row, name, value);
}

}  // namespace

EpisodeOutput runEpisode(const Scenario& scenario, int config_index, int episode_index,
                         bool keep_trace) {
  EpisodeOutput out;
  EpisodeRow& row = out.row;
  row.config = config_index;
  row.episode = episode_index;
  row.seed = deriveEpisodeSeed(scenario.seed, static_cast<std::uint64_t>(config_index),
                               static_cast<std::uint64_t>(episode_index));
  row.metrics.assign(metricRegistry().size(), std::numeric_limits<double>::quiet_NaN());
  try {
    const EpisodeSetup setup = drawEpisodeSetup(scenario, row.seed);
    EpisodeLoop loop(scenario, setup, keep_trace);
    EpisodeScoreInput in;
    std::vector<RunTrajectories>& runs = in.runs;
    bool finished = true;
    int reached = 0;
    if (scenario.mission.strategy == MissionKind::Square) {
      // UMBmark (Borenstein & Feng 1996): runs_per_direction clockwise squares, then as many
      // counter-clockwise, each from the same true start with odometry reset, as the experimenter
      // puts the robot back on its mark between runs.
      const Pose2 mark = setup.robot.start;
      const int n = scenario.mission.square.runs_per_direction;
      for (int k = 0; k < 2 * n && finished; ++k) {
        const bool clockwise = k < n;
        loop.sim().placeRobot(mark);
        loop.addEvent(std::string("umbmark run ") + std::to_string(k) +
                      (clockwise ? " clockwise" : " counter-clockwise"));
        runs.emplace_back();
        finished = loop.drive(squareRoute(scenario.mission.square.side_m, clockwise), runs.back());
        reached += loop.stack().pointsReached();
      }
    } else {
      runs.emplace_back();
      finished = loop.drive(waypointRoute(scenario.mission), runs.back());
      reached = loop.stack().pointsReached();
    }

    in.sim_time_s = loop.sim().time_s();
    in.distance_m = loop.distance_m();
    in.collisions = loop.sim().collisions();
    in.waypoints_reached = reached;
    in.lidar_min_range_m = loop.stack().lidarMinRange_m();
    in.square = scenario.mission.strategy == MissionKind::Square;
    in.square_side_m = scenario.mission.square.side_m;
    in.runs_per_direction = scenario.mission.square.runs_per_direction;
    in.nominal_track_m = scenario.odometry.track_m;
    in.score = &scenario.score;
    fill(row, scoreEpisode(in));
    row.status = finished ? EpisodeStatus::Ok : EpisodeStatus::Timeout;
    if (!finished) row.message = "mission unfinished at sim.max_time_s";
    if (keep_trace) out.trace = std::move(loop.trace());
  } catch (const std::exception& e) {
    row.status = EpisodeStatus::Error;
    row.message = e.what();
  }
  return out;
}

}  // namespace ab
