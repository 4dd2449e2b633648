// Building the replay JSON; see replay_json.hpp. Numbers are rounded to millimetres and
// milliradians: the page draws at a few pixels per centimetre, and the file stays small.
#include "analysis/report/replay_json.hpp"

#include <cmath>

#include "robot/stack/robot_stack.hpp"

namespace ab {
namespace {

using nlohmann::json;

double mm(double v) { return std::isfinite(v) ? std::round(v * 1000.0) / 1000.0 : 0.0; }

json box(const std::string& name, const Vec2& center, const Vec2& size, double yaw) {
  return {{"name", name},     {"x", mm(center[0])}, {"y", mm(center[1])},
          {"w", mm(size[0])}, {"h", mm(size[1])},   {"yaw", mm(yaw)}};
}

json points(const std::vector<Eigen::Vector2d>& path) {
  json out = json::array();
  for (const Eigen::Vector2d& p : path) out.push_back({mm(p.x()), mm(p.y())});
  return out;
}

json pose(const Pose2& p) { return {mm(p.x_m), mm(p.y_m), mm(p.yaw_rad)}; }

json storePlan(const World& w, const std::vector<Block>& blocks) {
  json walls = json::array(), shelves = json::array(), tables = json::array(), b = json::array();
  for (const BoxObstacle& o : w.walls)
    walls.push_back(box(o.name, o.center_m, o.size_m, o.yaw_rad));
  for (const ShelfUnit& o : w.shelves)
    shelves.push_back(box(o.name, o.center_m, o.size_m, o.yaw_rad));
  for (const BoxObstacle& o : w.tables)
    tables.push_back(box(o.name, o.center_m, o.size_m, o.yaw_rad));
  for (const Block& k : blocks)
    b.push_back({mm(k.center_m[0]), mm(k.center_m[1]), mm(k.center_m[2])});
  return {{"floor",
           {mm(w.floor_center_m[0]), mm(w.floor_center_m[1]), mm(w.floor_size_m[0]),
            mm(w.floor_size_m[1])}},
          {"walls", walls},
          {"shelves", shelves},
          {"tables", tables},
          {"blocks", b}};
}

json frames(const ReplayRecording& rec) {
  json out = json::array();
  for (const ReplayFrame& f : rec.frames) {
    json lidar = json::array();
    // Whole centimetres (-1: nothing in range): shorter than decimals in the page.
    for (float r : f.lidar_m)
      lidar.push_back(std::isfinite(r) ? static_cast<int>(std::lround(r * 100.0)) : -1);
    json joints = json::array();
    for (double q : f.arm_joints) joints.push_back(mm(q));
    out.push_back({{"t", mm(f.t_s)},
                   {"truth", pose(f.truth)},
                   {"belief", pose(f.belief)},
                   {"lidar", lidar},
                   {"grasp", f.grasp_state},
                   {"arm", joints},
                   {"held", f.held_block},
                   {"basket", f.blocks_in_basket},
                   {"collisions", f.base_collisions}});
  }
  return out;
}

json maps(const ReplayRecording& rec) {
  json out = json::array();
  for (const MapSnapshot& m : rec.maps) {
    json entry = {{"t", mm(m.t_s)}, {"blocks_seen", points(m.blocks_seen_m)}};
    if (m.map.geometry.cells() > 0) {
      const GridGeometry& g = m.map.geometry;
      entry["grid"] = {{"x0", mm(g.origin_x_m)}, {"y0", mm(g.origin_y_m)},
                       {"res", g.resolution_m},  {"w", g.width},
                       {"h", g.height},          {"cells", runLengthCells(m.map)}};
    }
    out.push_back(std::move(entry));
  }
  return out;
}

json plans(const EpisodeTrace& trace) {
  json out = json::array();
  for (const PlanTrace& p : trace.plans)
    out.push_back({{"t", mm(p.t_s)},
                   {"purpose", p.purpose},
                   {"solved", p.plan.solved},
                   {"raw", points(p.plan.raw_path_m)},
                   {"smoothed", points(p.plan.smoothed_path_m)}});
  return out;
}

json events(const std::vector<std::string>& lines) {
  json out = json::array();
  for (const std::string& line : lines) {
    const std::size_t space = line.find(' ');
    out.push_back({{"t", std::atof(line.substr(0, space).c_str())},
                   {"what", space == std::string::npos ? "" : line.substr(space + 1)}});
  }
  return out;
}

}  // namespace

std::string runLengthCells(const CellMap& map) {
  std::string out;
  std::size_t i = 0;
  while (i < map.cells.size()) {
    std::size_t j = i;
    while (j < map.cells.size() && map.cells[j] == map.cells[i]) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(static_cast<int>(map.cells[i])) + ":" + std::to_string(j - i);
    i = j;
  }
  return out;
}

std::vector<Eigen::Vector2d> routeWorld(const Scenario& scenario, const Pose2& true_start) {
  std::vector<Eigen::Vector2d> out;
  // A mission of one run along a given route (the waypoints) has that route drawn.
  const std::unique_ptr<Mission> mission = makeMission(scenario.mission, *scenario.components);
  const MissionProtocol protocol = mission->protocol();
  if (protocol.runs != 1 || protocol.task != MissionTask::FollowRoute) return out;
  out.emplace_back(true_start.x_m, true_start.y_m);
  for (const RoutePoint& p : mission->route({})) {
    const Pose2 w = true_start.compose({p.at.x_m, p.at.y_m, 0.0});
    out.emplace_back(w.x_m, w.y_m);
  }
  return out;
}

json replayJson(const Scenario& scenario, const EpisodeRow& row, const std::vector<Block>& blocks,
                const EpisodeTrace& trace) {
  const ReplayRecording& rec = trace.replay;
  const Pose2 start = trace.truth.empty() ? Pose2{} : trace.truth.front().pose;
  return {{"config", row.config},
          {"episode", row.episode},
          {"seed", std::to_string(row.seed)},
          {"status", std::string(statusName(row.status))},
          {"message", row.message},
          {"store", storePlan(scenario.world, blocks)},
          {"route", points(routeWorld(scenario, start))},
          {"plans", plans(trace)},
          {"lidar",
           {{"angle_min", rec.lidar_angle_min_rad},
            {"angle_step", rec.lidar_angle_step_rad},
            {"mount", {mm(rec.lidar_mount_x_m), mm(rec.lidar_mount_y_m)}}}},
          {"frames", frames(rec)},
          {"maps", maps(rec)},
          {"events", events(trace.events)},
          {"duration", trace.truth.empty() ? 0.0 : mm(trace.truth.back().t_s)}};
}

}  // namespace ab
