// The map pictures; see render_map.hpp.
#include "tool/render_map.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "robot/mapping/frontiers.hpp"
#include "robot/mapping/true_map.hpp"
#include "tool/render_canvas.hpp"

namespace ab::cli {
namespace {

cv::Vec3b cellColour(Cell c) {
  switch (c) {
    case Cell::Free:
      return toVec3b(colour::kFree);
    case Cell::Occupied:
      return toVec3b(colour::kOccupied);
    case Cell::Unknown:
      break;
  }
  return toVec3b(colour::kUnknown);
}

// The built map's agreement with the truth in one cell (score/map_score.hpp's classes).
cv::Vec3b disagreementColour(Cell built, bool truly_occupied) {
  if (built == Cell::Occupied && !truly_occupied) return toVec3b(colour::kFalseObstacle);
  if (built == Cell::Free && truly_occupied) return toVec3b(colour::kMissedObstacle);
  return cellColour(built);
}

// A floor picture with one colour per cell of `geometry`.
cv::Mat cellPanel(const World& world, const GridGeometry& geometry,
                  const std::vector<cv::Vec3b>& per_cell) {
  TopView view(world, colour::kUnknown);  // off the grid: nothing known
  paintCells(view, geometry, cellImage(geometry, per_cell));
  return view.image();
}

std::vector<cv::Vec3b> builtColours(const CellMap& built) {
  std::vector<cv::Vec3b> colours(built.cells.size());
  for (std::size_t i = 0; i < built.cells.size(); ++i) colours[i] = cellColour(built.cells[i]);
  return colours;
}

}  // namespace

cv::Mat drawBuiltVsTrue(const World& world, const CellMap& built, const BinaryGrid& truth) {
  const GridGeometry& g = built.geometry;
  if (truth.occupied.size() != g.cells() || built.cells.size() != g.cells())
    throw std::invalid_argument("drawBuiltVsTrue: the true map's grid differs from the built one");
  std::vector<cv::Vec3b> true_colours(g.cells()), diff_colours(g.cells());
  for (std::size_t i = 0; i < g.cells(); ++i) {
    true_colours[i] = cellColour(truth.occupied[i] ? Cell::Occupied : Cell::Free);
    diff_colours[i] = disagreementColour(built.cells[i], truth.occupied[i] != 0);
  }
  const std::vector<LegendEntry> built_legend = {
      {colour::kFree, "free"}, {colour::kOccupied, "occupied"}, {colour::kUnknown, "unknown"}};
  const std::vector<LegendEntry> true_legend = {{colour::kFree, "free"},
                                                {colour::kOccupied, "obstacle"}};
  const std::vector<LegendEntry> diff_legend = {{colour::kFree, "agree free"},
                                                {colour::kOccupied, "agree obstacle"},
                                                {colour::kFalseObstacle, "false obstacle"},
                                                {colour::kMissedObstacle, "missed obstacle"},
                                                {colour::kUnknown, "unobserved"}};
  const std::vector<cv::Mat> panels = {
      withHeader(cellPanel(world, g, builtColours(built)), "built map (robot's, at the end)",
                 built_legend),
      withHeader(cellPanel(world, g, true_colours), "true map (same grid)", true_legend),
      withHeader(cellPanel(world, g, diff_colours), "built vs true", diff_legend)};
  return sideBySide(panels);
}

cv::Mat drawFrontiers(const World& world, const CellMap& built,
                      std::span<const Eigen::Vector2d> goals_m, int min_cluster_cells) {
  const GridGeometry& g = built.geometry;
  std::vector<cv::Vec3b> colours = builtColours(built);
  const std::vector<std::uint8_t> frontier = frontierMask(built);
  for (std::size_t i = 0; i < g.cells(); ++i)
    if (frontier[i]) colours[i] = toVec3b(colour::kFrontier);
  TopView view(world, colour::kUnknown);
  paintCells(view, g, cellImage(g, colours));
  for (const FrontierCluster& c : frontierClusters(built, min_cluster_cells))
    cv::drawMarker(view.image(), view.px(c.centroid_m), colour::kFrontier, cv::MARKER_CROSS, 14, 2);
  drawPolyline(view, goals_m, colour::kGoal, 1);
  for (std::size_t k = 0; k < goals_m.size(); ++k)
    drawNumberedMarker(view, goals_m[k], static_cast<int>(k + 1), colour::kGoal);
  const std::vector<LegendEntry> legend = {
      {colour::kFree, "free"},
      {colour::kOccupied, "occupied"},
      {colour::kUnknown, "unknown"},
      {colour::kFrontier,
       "frontier cell (x: cluster of >= " + std::to_string(min_cluster_cells) + ")"},
      {colour::kGoal, "exploration goal, in order"}};
  return withHeader(
      view.image(),
      "frontiers of the built map, " + std::to_string(goals_m.size()) + " exploration goals",
      legend);
}

void writeMapPictures(const Scenario& scenario, const EpisodeTrace& trace,
                      const std::filesystem::path& dir, std::ostream& notes) {
  if (!trace.built_map) {
    notes << "aislebench render: map_built_vs_true.png and frontiers.png skipped: "
          << (scenario.mapping.enabled ? "the episode kept no built map"
                                       : "the scenario has no built map (mapping.enabled is false)")
          << "\n";
    return;
  }
  const CellMap& built = *trace.built_map;
  const BinaryGrid truth = rasterizeWorld(scenario.world, built.geometry);
  writePng(dir / "map_built_vs_true.png", drawBuiltVsTrue(scenario.world, built, truth));
  writePng(dir / "frontiers.png", drawFrontiers(scenario.world, built, trace.exploration_goals_m,
                                                scenario.exploration.min_frontier_cells));
}

}  // namespace ab::cli
