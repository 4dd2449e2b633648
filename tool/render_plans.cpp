// The plan pictures; see render_plans.hpp.
#include "tool/render_plans.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "robot/mapping/true_map.hpp"
#include "robot/planning/cspace.hpp"
#include "sim/score/trajectory_length.hpp"
#include "tool/render_canvas.hpp"

namespace ab::cli {
namespace {

TopView spaceView(const World& world, const PlanSpace& space) {
  const GridGeometry& g = space.cspace.geometry;
  std::vector<cv::Vec3b> colours(g.cells());
  for (std::size_t i = 0; i < g.cells(); ++i)
    colours[i] = toVec3b(space.obstacles.occupied[i] ? colour::kObstacle
                         : space.cspace.occupied[i]  ? colour::kInflated
                                                     : colour::kFree);
  TopView view(world, colour::kObstacle);  // off the grid counts as obstacle
  paintCells(view, g, cellImage(g, colours));
  return view;
}

// Where the plan starts and (when known) ends: the exact path has both ends whenever it was
// found; otherwise the planner's raw path (which ends at the goal only when solved).
void drawEnds(TopView& view, const PlanResult& r) {
  const std::vector<Eigen::Vector2d>& ends = r.optimal.found ? r.optimal.points_m : r.raw_path_m;
  if (ends.empty()) return;
  cv::circle(view.image(), view.px(ends.front()), 6, colour::kText, 2);
  if (r.optimal.found || r.solved)
    cv::drawMarker(view.image(), view.px(ends.back()), colour::kText, cv::MARKER_TILTED_CROSS, 14,
                   2);
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f m", v);
  return buf;
}

}  // namespace

PlanSpace trueMapSpace(const Scenario& scenario, const GridGeometry& geometry) {
  PlanSpace space;
  space.obstacles = rasterizeWorld(scenario.world, geometry);
  space.cspace = inflateGrid(space.obstacles,
                             scenario.robot.base.footprint_radius_m + scenario.planner.margin_m);
  return space;
}

double planPathRatio(const PlanResult& plan) {
  if (!plan.solved || !plan.optimal.found || !(plan.optimal.length_m > 0.0))
    return std::numeric_limits<double>::quiet_NaN();
  return pathLength(plan.smoothed_path_m) / plan.optimal.length_m;
}

std::string planTitle(const PlanTrace& plan, int number, const std::string& planner) {
  char head[160];
  std::snprintf(head, sizeof head, "plan %d | %s | t %.1f s | %s | ", number, plan.purpose.c_str(),
                plan.t_s, planner.c_str());
  const PlanResult& r = plan.plan;
  if (!r.solved) return head + ("not solved: " + r.status);
  const double ratio = planPathRatio(r);
  if (std::isnan(ratio)) return head + std::string("path_ratio n/a (no exact reference)");
  char tail[96];
  std::snprintf(tail, sizeof tail, "path_ratio %.3f (%s / %s)", ratio,
                metres(pathLength(r.smoothed_path_m)).c_str(), metres(r.optimal.length_m).c_str());
  return head + std::string(tail);
}

cv::Mat drawPlan(const World& world, const PlanSpace& space, const PlanTrace& plan, int number,
                 const std::string& planner) {
  TopView view = spaceView(world, space);
  const PlanResult& r = plan.plan;
  for (const auto& e : r.graph_edges_m)
    cv::line(view.image(), view.px(e[0]), view.px(e[1]), colour::kTreeEdge, 1);
  // Drawn in this order so the smoothed path, the one driven, stays on top where they overlap;
  // the exact path is wider, so where the smoothed path follows it a green rim still shows.
  if (r.optimal.found) drawPolyline(view, r.optimal.points_m, colour::kOptimalPath, 5);
  drawPolyline(view, r.raw_path_m, colour::kRawPath, 2);
  drawPolyline(view, r.smoothed_path_m, colour::kSmoothedPath, 2);
  drawEnds(view, r);
  const std::vector<LegendEntry> legend = {
      {colour::kObstacle, "obstacle"},
      {colour::kInflated, "inflated (footprint + margin)"},
      {colour::kTreeEdge, "tree/roadmap (" + std::to_string(r.graph_edges_m.size()) + " edges)"},
      {colour::kRawPath, "raw " + metres(pathLength(r.raw_path_m))},
      {colour::kSmoothedPath, "smoothed " + metres(pathLength(r.smoothed_path_m))},
      {colour::kOptimalPath,
       r.optimal.found ? "exact shortest " + metres(r.optimal.length_m) : "exact: none"}};
  return withHeader(view.image(), planTitle(plan, number, planner), legend);
}

cv::Mat drawPlansOverlay(const World& world, const PlanSpace& space,
                         std::span<const PlanTrace> plans, const std::string& planner) {
  TopView view = spaceView(world, space);
  for (const PlanTrace& p : plans)
    if (p.plan.optimal.found) drawPolyline(view, p.plan.optimal.points_m, colour::kOptimalPath, 1);
  int solved = 0;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const PlanResult& r = plans[k].plan;
    drawPolyline(view, r.smoothed_path_m, colour::kSmoothedPath, 2);
    if (r.solved) ++solved;
    if (!r.smoothed_path_m.empty())
      drawNumberedMarker(view, r.smoothed_path_m.back(), static_cast<int>(k + 1),
                         r.solved ? colour::kSmoothedPath : colour::kFailed);
  }
  const std::vector<LegendEntry> legend = {{colour::kObstacle, "obstacle"},
                                           {colour::kInflated, "inflated"},
                                           {colour::kSmoothedPath, "smoothed path, k at its end"},
                                           {colour::kFailed, "k: not solved"},
                                           {colour::kOptimalPath, "exact shortest"}};
  return withHeader(view.image(),
                    "all " + std::to_string(plans.size()) + " plans (" + std::to_string(solved) +
                        " solved) | " + planner,
                    legend);
}

// The mission plans paths: it explores (the autonomous mission) or is a planner study.
static bool missionPlans(const MissionParams& mission, const Components& components) {
  const MissionProtocol p = makeMission(mission, components)->protocol();
  return p.task != MissionTask::FollowRoute;
}

void writePlanPictures(const Scenario& scenario, const EpisodeTrace& trace,
                       const std::filesystem::path& dir, std::ostream& notes) {
  if (trace.plans.empty()) {
    notes << "aislebench render: plan_NNN.png and plans_all.png skipped: the episode made no "
             "plans"
          << (missionPlans(scenario.mission, *scenario.components)
                  ? ""
                  : " (only a mission that explores, or a planner study, plans; mission '" +
                        scenario.mission.strategy + "' does not)")
          << "\n";
    return;
  }
  const GridGeometry geometry = trace.built_map
                                    ? trace.built_map->geometry
                                    : floorGeometry(scenario.world, scenario.mapping.resolution_m);
  const PlanSpace space = trueMapSpace(scenario, geometry);
  const std::string& planner = scenario.planner.name;
  for (std::size_t k = 0; k < trace.plans.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "plan_%03zu.png", k + 1);
    writePng(dir / name,
             drawPlan(scenario.world, space, trace.plans[k], static_cast<int>(k + 1), planner));
  }
  writePng(dir / "plans_all.png", drawPlansOverlay(scenario.world, space, trace.plans, planner));
}

}  // namespace ab::cli
