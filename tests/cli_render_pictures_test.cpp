// The map and plan pictures of `aislebench render` on a hand-made 6 x 4 m store with one shelf:
// pixel classes at known cells of each map panel, the frontier cells and goals, the cspace and
// each path's colour at known segments of a plan, and the notes when the trace lacks the data.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "robot/mapping/true_map.hpp"
#include "robot/planning/visibility_graph.hpp"
#include "tool/render_canvas.hpp"
#include "tool/render_map.hpp"
#include "tool/render_plans.hpp"

namespace ab::cli {
namespace {

namespace fs = std::filesystem;

// Floor x 0..6, y 0..4 (300 x 200 px); shelf x 2..4, y 1.75..2.25. At 0.1 m a cell is 5 x 5 px.
World store() {
  World w;
  w.floor_size_m = {6.0, 4.0};
  w.floor_center_m = {3.0, 2.0};
  ShelfUnit u;
  u.center_m = {3.0, 2.0};
  u.size_m = {2.0, 0.5};
  w.shelves = {u};
  return w;
}

GridGeometry grid() { return floorGeometry(store(), 0.1); }

// The pixel at the centre of cell (ix, iy): x = 0.1 ix + 0.05 -> u = 5 ix + 2; y likewise with
// the image's rows counted down from y = 4 -> v = 197 - 5 iy. Panel k of a row starts at
// k (300 + gap) px, below the header band.
cv::Vec3b cellPixel(const cv::Mat& img, int ix, int iy, int panel = 0) {
  return img.at<cv::Vec3b>(kHeaderPx + 197 - 5 * iy, panel * (300 + kPanelGapPx) + 5 * ix + 2);
}
// The pixel containing world point (x, y) of a single panel.
cv::Vec3b worldPixel(const cv::Mat& img, double x_m, double y_m) {
  return img.at<cv::Vec3b>(kHeaderPx + static_cast<int>((4.0 - y_m) * 50.0),
                           static_cast<int>(x_m * 50.0));
}

const cv::Vec3b kWhite(255, 255, 255), kBlack(0, 0, 0), kGrey(128, 128, 128);
const cv::Vec3b kRed(0, 0, 255), kBlue(255, 0, 0);

// All free, except: (5, 5) occupied in free space, (30, 20) free inside the shelf, (25, 20)
// occupied inside the shelf, (50, 30) unknown, and the strip ix 55..59 unknown.
CellMap builtMap() {
  CellMap m{grid(), std::vector<Cell>(grid().cells(), Cell::Free)};
  auto set = [&m](int ix, int iy, Cell c) { m.cells[m.geometry.index(ix, iy)] = c; };
  set(5, 5, Cell::Occupied);
  set(30, 20, Cell::Free);
  set(25, 20, Cell::Occupied);
  set(50, 30, Cell::Unknown);
  for (int iy = 0; iy < 40; ++iy)
    for (int ix = 55; ix < 60; ++ix) set(ix, iy, Cell::Unknown);
  return m;
}

TEST(CliRenderPictures, MapPanelsShowBuiltTrueAndDisagreementAtKnownCells) {
  const CellMap built = builtMap();
  const cv::Mat img = drawBuiltVsTrue(store(), built, rasterizeWorld(store(), built.geometry));
  ASSERT_EQ(img.rows, kHeaderPx + 200);
  ASSERT_EQ(img.cols, 3 * 300 + 2 * kPanelGapPx);
  // Built map: its own three classes.
  EXPECT_EQ(cellPixel(img, 5, 5, 0), kBlack);
  EXPECT_EQ(cellPixel(img, 30, 20, 0), kWhite);
  EXPECT_EQ(cellPixel(img, 25, 20, 0), kBlack);
  EXPECT_EQ(cellPixel(img, 50, 30, 0), kGrey);
  EXPECT_EQ(cellPixel(img, 10, 10, 0), kWhite);
  // True map: the shelf covers cells ix 20..39 (x 2.0..4.0) and iy 17..22 (y 1.7..2.3 overlap
  // y 1.75..2.25); cell 40 only touches the shelf's edge.
  EXPECT_EQ(cellPixel(img, 5, 5, 1), kWhite);
  EXPECT_EQ(cellPixel(img, 30, 20, 1), kBlack);
  EXPECT_EQ(cellPixel(img, 20, 17, 1), kBlack);
  EXPECT_EQ(cellPixel(img, 39, 22, 1), kBlack);
  EXPECT_EQ(cellPixel(img, 40, 20, 1), kWhite);
  EXPECT_EQ(cellPixel(img, 30, 16, 1), kWhite);
  EXPECT_EQ(cellPixel(img, 50, 30, 1), kWhite);
  // Disagreement: false obstacle red, missed obstacle blue, agreement as built, unobserved grey.
  EXPECT_EQ(cellPixel(img, 5, 5, 2), kRed);
  EXPECT_EQ(cellPixel(img, 30, 20, 2), kBlue);
  EXPECT_EQ(cellPixel(img, 25, 20, 2), kBlack);
  EXPECT_EQ(cellPixel(img, 50, 30, 2), kGrey);
  EXPECT_EQ(cellPixel(img, 57, 10, 2), kGrey);
  EXPECT_EQ(cellPixel(img, 10, 10, 2), kWhite);
  // The gap between panels and the header band stay white; the title is written in the band.
  EXPECT_EQ(img.at<cv::Vec3b>(kHeaderPx + 100, 300 + kPanelGapPx / 2), kWhite);
  EXPECT_GT(cv::countNonZero(img(cv::Rect(0, 0, 300, 24)).clone().reshape(1) != 255), 0);
}

TEST(CliRenderPictures, FrontiersMarkCellsNextToUnknownAndGoalsInOrder) {
  const std::vector<Eigen::Vector2d> goals = {{1.0, 1.0}, {1.0, 3.0}};
  const cv::Mat img = drawFrontiers(store(), builtMap(), goals, 8);
  ASSERT_EQ(img.rows, kHeaderPx + 200);
  ASSERT_EQ(img.cols, 300);
  const cv::Vec3b orange = toVec3b(colour::kFrontier), magenta = toVec3b(colour::kGoal);
  EXPECT_NE(orange, magenta);
  // Column ix 54 borders the unknown strip; so do the 4 neighbours of (50, 30).
  for (int iy : {0, 10, 39}) EXPECT_EQ(cellPixel(img, 54, iy), orange) << iy;
  EXPECT_EQ(cellPixel(img, 50, 29), orange);
  EXPECT_EQ(cellPixel(img, 49, 30), orange);
  EXPECT_EQ(cellPixel(img, 53, 10), kWhite);
  EXPECT_EQ(cellPixel(img, 50, 30), kGrey);
  EXPECT_EQ(cellPixel(img, 58, 5), kGrey);
  EXPECT_EQ(cellPixel(img, 5, 5), kBlack);
  // The 40-cell cluster's centroid (5.45, 2.0) gets a cross whose arm reaches into the unknown
  // strip; the 4-cell cluster (< 8) gets none, so the unknown cell at its centre stays grey.
  EXPECT_EQ(img.at<cv::Vec3b>(kHeaderPx + 100, 277), orange);
  // Goals: discs at (1, 1) and (1, 3), joined by a line in order.
  EXPECT_EQ(worldPixel(img, 1.0, 1.0), magenta);
  EXPECT_EQ(worldPixel(img, 1.0, 3.0), magenta);
  EXPECT_EQ(worldPixel(img, 1.0, 2.0), magenta);
  EXPECT_EQ(worldPixel(img, 2.0, 2.0 + 1.0), kWhite);
}

// A plan around the shelf's lower side, with hand-made raw path and tree edges and the exact
// shortest path from the visibility graph of the picture's own cspace.
PlanTrace planAroundShelf(const PlanSpace& space) {
  PlanTrace p;
  p.t_s = 12.5;
  p.purpose = "explore";
  PlanResult& r = p.plan;
  r.solved = true;
  r.status = "Exact solution";
  r.raw_path_m = {{1.0, 2.0}, {2.0, 3.2}, {4.0, 3.2}, {5.0, 2.0}};
  r.smoothed_path_m = {{1.0, 2.0}, {1.5, 1.05}, {4.5, 1.05}, {5.0, 2.0}};
  r.graph_edges_m = {{Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(1.0, 0.6)},
                     {Eigen::Vector2d(1.0, 0.6), Eigen::Vector2d(3.0, 0.6)}};
  r.optimal = VisibilityGraph(space.cspace).shortestPath({1.0, 2.0}, {5.0, 2.0});
  return p;
}

PlanSpace storeSpace() {
  Scenario s;
  s.world = store();
  s.robot.base.footprint_radius_m = 0.272;
  s.planner.margin_m = 0.05;
  return trueMapSpace(s, grid());
}

TEST(CliRenderPictures, PlanShowsCspaceTreeAndEachPathInItsColour) {
  const PlanSpace space = storeSpace();
  const PlanTrace plan = planAroundShelf(space);
  // Inflation 0.322 m: below the shelf (cells iy 17..) rows 13..16 are blocked (gap <= 0.3 m),
  // the lowest one for ix 18..41 (gap in x <= 0.1 m); so the shortest path runs (1, 2) ->
  // (1.8, 1.3) -> (4.2, 1.3) -> (5, 2): 2 * hypot(0.8, 0.7) + 2.4 m.
  ASSERT_TRUE(plan.plan.optimal.found);
  EXPECT_NEAR(plan.plan.optimal.length_m, 2.0 * std::hypot(0.8, 0.7) + 2.4, 1e-9);
  const cv::Mat img = drawPlan(store(), space, plan, 2, "rrtconnect");
  ASSERT_EQ(img.rows, kHeaderPx + 200);
  const cv::Vec3b raw = toVec3b(colour::kRawPath), smoothed = toVec3b(colour::kSmoothedPath),
                  optimal = toVec3b(colour::kOptimalPath), edge = toVec3b(colour::kTreeEdge),
                  obstacle = toVec3b(colour::kObstacle), inflated = toVec3b(colour::kInflated);
  for (const cv::Vec3b& c : {raw, optimal, edge, obstacle, inflated, kWhite})
    EXPECT_NE(c, smoothed);
  EXPECT_NE(raw, optimal);
  EXPECT_NE(obstacle, inflated);
  // Each line at a point of a known segment, away from the others.
  EXPECT_EQ(worldPixel(img, 3.0, 1.05), smoothed);
  EXPECT_EQ(worldPixel(img, 3.0, 1.3), optimal);
  EXPECT_EQ(worldPixel(img, 3.0, 3.2), raw);
  EXPECT_EQ(worldPixel(img, 2.0, 0.6), edge);
  EXPECT_EQ(worldPixel(img, 1.0, 1.3), edge);
  // The configuration space: shelf cells, inflated cells (the rows 0.3 m above the shelf's cells
  // but not 0.4 m, the diagonal (17, 25) at hypot(0.2, 0.2) < 0.322 but not (16, 26) at
  // hypot(0.3, 0.3), and the floor's border, which counts as obstacle) and free cells.
  EXPECT_EQ(cellPixel(img, 30, 20), obstacle);
  EXPECT_EQ(cellPixel(img, 30, 15), inflated);
  EXPECT_EQ(cellPixel(img, 30, 26), inflated);
  EXPECT_EQ(cellPixel(img, 30, 27), kWhite);
  EXPECT_EQ(cellPixel(img, 17, 25), inflated);
  EXPECT_EQ(cellPixel(img, 16, 26), kWhite);
  EXPECT_EQ(cellPixel(img, 3, 30), inflated);
  EXPECT_EQ(cellPixel(img, 4, 30), kWhite);
}

TEST(CliRenderPictures, TitleGivesThePlansPathRatio) {
  const PlanSpace space = storeSpace();
  PlanTrace plan = planAroundShelf(space);
  // Smoothed: 2 * hypot(0.5, 0.95) + 3 = 5.14709 m; exact 4.52603 m; ratio 1.13722.
  EXPECT_NEAR(planPathRatio(plan.plan), 5.147091055358389 / 4.52602916254693, 1e-9);
  EXPECT_EQ(planTitle(plan, 2, "rrtconnect"),
            "plan 2 | explore | t 12.5 s | rrtconnect | path_ratio 1.137 (5.147 m / 4.526 m)");
  plan.plan.solved = false;
  plan.plan.status = "Approximate solution";
  EXPECT_TRUE(std::isnan(planPathRatio(plan.plan)));
  EXPECT_EQ(planTitle(plan, 7, "rrt"),
            "plan 7 | explore | t 12.5 s | rrt | not solved: Approximate solution");
}

TEST(CliRenderPictures, OverlayDrawsEveryPlansSmoothedPath) {
  const PlanSpace space = storeSpace();
  PlanTrace above = planAroundShelf(space);
  above.plan.smoothed_path_m = {{1.0, 2.0}, {1.5, 3.2}, {4.5, 3.2}, {5.0, 2.0}};
  const std::vector<PlanTrace> plans = {planAroundShelf(space), above};
  const cv::Mat img = drawPlansOverlay(store(), space, plans, "rrtconnect");
  EXPECT_EQ(worldPixel(img, 3.0, 1.05), toVec3b(colour::kSmoothedPath));
  EXPECT_EQ(worldPixel(img, 3.0, 3.2), toVec3b(colour::kSmoothedPath));
  EXPECT_EQ(worldPixel(img, 3.0, 1.3), toVec3b(colour::kOptimalPath));
  EXPECT_EQ(worldPixel(img, 3.0, 3.0), kWhite);  // raw paths are not part of the overlay
}

class CliRenderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("ab_render_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliRenderFiles, MissingDataGivesOneNotePerPictureKind) {
  Scenario s;
  s.world = store();
  s.mapping.enabled = true;
  std::ostringstream notes;
  writeMapPictures(s, EpisodeTrace{}, dir_, notes);
  writePlanPictures(s, EpisodeTrace{}, dir_, notes);
  EXPECT_EQ(notes.str(),
            "aislebench render: map_built_vs_true.png and frontiers.png skipped: the episode kept "
            "no built map\n"
            "aislebench render: plan_NNN.png and plans_all.png skipped: the episode made no plans "
            "(only a mission that explores, or a planner study, plans; mission 'waypoints' does "
            "not)\n");
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(CliRenderFiles, TraceWithMapAndPlansWritesEveryPicture) {
  Scenario s;
  s.world = store();
  s.mapping.resolution_m = 0.1;
  EpisodeTrace trace;
  trace.built_map = builtMap();
  trace.exploration_goals_m = {{1.0, 1.0}};
  trace.plans = {planAroundShelf(storeSpace()), planAroundShelf(storeSpace())};
  std::ostringstream notes;
  writeMapPictures(s, trace, dir_, notes);
  writePlanPictures(s, trace, dir_, notes);
  EXPECT_EQ(notes.str(), "");
  for (const char* name :
       {"map_built_vs_true.png", "frontiers.png", "plan_001.png", "plan_002.png", "plans_all.png"})
    EXPECT_TRUE(fs::exists(dir_ / name)) << name;
  EXPECT_FALSE(fs::exists(dir_ / "plan_003.png"));
  // The file holds the drawn picture (PNG is lossless).
  const cv::Mat back = cv::imread((dir_ / "plan_001.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(back.rows, kHeaderPx + 200);
  EXPECT_EQ(worldPixel(back, 3.0, 1.05), toVec3b(colour::kSmoothedPath));
  const cv::Mat map = cv::imread((dir_ / "map_built_vs_true.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(cellPixel(map, 5, 5, 2), kRed);
}

}  // namespace
}  // namespace ab::cli
