// The built-in missions; see builtin_missions.hpp.
#include "robot/stack/builtin_missions.hpp"

#include <memory>
#include <string>

namespace ab {
namespace {

// The reference project's route: its waypoints, stopping to grasp where an action says so.
class WaypointMission final : public Mission {
 public:
  explicit WaypointMission(const MissionContext& k) : route_(waypointRoute(k.mission)) {}
  MissionProtocol protocol() const override { return {}; }
  std::vector<RoutePoint> route(const RunStart&) const override { return route_; }

 private:
  std::vector<RoutePoint> route_;
};

// UMBmark (Borenstein & Feng 1996): runs_per_direction clockwise squares, then as many
// counter-clockwise, each from the same true start with odometry reset, as the experimenter
// puts the robot back on its mark between runs.
class SquareMission final : public Mission {
 public:
  explicit SquareMission(const MissionContext& k) : square_(k.mission.square) {}
  MissionProtocol protocol() const override {
    MissionProtocol p;
    p.runs = 2 * square_.runs_per_direction;
    p.back_to_mark = true;
    p.scores.umbmark = true;
    p.scores.store = false;
    return p;
  }
  std::vector<RoutePoint> route(const RunStart& run) const override {
    return squareRoute(square_.side_m, clockwise(run));
  }
  std::string runLabel(const RunStart& run) const override {
    return "umbmark run " + std::to_string(run.index) +
           (clockwise(run) ? " clockwise" : " counter-clockwise");
  }

 private:
  static bool clockwise(const RunStart& run) { return run.index < run.count / 2; }
  SquareParams square_;
};

// The pick mission: the robot finds the blocks itself (camera, lidar map, planner, IK arm).
class AutonomousPickMission final : public Mission {
 public:
  MissionProtocol protocol() const override {
    MissionProtocol p;
    p.task = MissionTask::CollectBlocks;
    p.hold = ArmHold::Tuck;
    p.needs_camera = true;
    p.needs_lidar_map = true;
    p.needs_ik_arm = true;
    return p;
  }
  std::vector<RoutePoint> route(const RunStart&) const override { return {}; }
};

class PlanQueriesMission final : public Mission {
 public:
  MissionProtocol protocol() const override {
    MissionProtocol p;
    p.task = MissionTask::PlanQueries;
    p.scores.trajectory = false;
    p.scores.store = false;
    p.camera_frames = false;
    return p;
  }
  std::vector<RoutePoint> route(const RunStart&) const override { return {}; }
};

}  // namespace

std::vector<RoutePoint> waypointRoute(const MissionParams& mission) {
  std::vector<RoutePoint> route;
  for (const Waypoint& w : mission.waypoints)
    route.push_back({{w.x_m, w.y_m}, w.action >= 0 || w.heading_rad, w.action, w.heading_rad});
  return route;
}

std::vector<RoutePoint> squareRoute(double side_m, bool clockwise) {
  const double s = clockwise ? -side_m : side_m;
  return {{{side_m, 0.0}}, {{side_m, s}}, {{0.0, s}}, {{0.0, 0.0}, true}};
}

void addBuiltinMissions(MissionTable& table) {
  table.add({"waypoints",
             "the reference project's route: mission.waypoints in the start's frame, grasping "
             "high (action 1) or low (action 0) where a waypoint says so",
             {},
             [](const MissionContext& k) { return std::make_unique<WaypointMission>(k); }});
  table.add({"square",
             "UMBmark: mission.square.runs_per_direction squares each way from the same mark, "
             "scored by the return-position errors",
             {},
             [](const MissionContext& k) { return std::make_unique<SquareMission>(k); }});
  table.add({"autonomous",
             "the pick mission: explore on the lidar map, see blocks with the camera, plan to "
             "them and collect them into the basket (mission.autonomous.*)",
             {},
             [](const MissionContext&) { return std::make_unique<AutonomousPickMission>(); }});
  table.add({"plan_queries",
             "planner only, no driving: seeded goals on the store plan, each planned from the "
             "one before and scored against the exact shortest path (mission.queries.*)",
             {},
             [](const MissionContext&) { return std::make_unique<PlanQueriesMission>(); }});
}

}  // namespace ab
