// top_view.png of `aislebench render` on a hand-made 20 x 4 m store: walls, table, shelf, a
// collected and a missed block at known pixels, the 1 m scale bar, the title and legend band; and
// which blocks the episode's events say reached the basket.
#include <gtest/gtest.h>

#include "tool/render_top_view.hpp"

namespace ab::cli {
namespace {

// Floor x 0..20, y 0..4 (1000 x 200 px below the header band: wide enough for the legend).
World store() {
  World w;
  w.floor_size_m = {20.0, 4.0};
  w.floor_center_m = {10.0, 2.0};
  w.walls = {{"west", {0.1, 2.0}, {0.2, 4.0}, 0.0, 2.0}};
  w.tables = {{"table", {5.0, 1.0}, {1.0, 0.6}, 0.0, 0.8}};
  ShelfUnit u;
  u.center_m = {3.0, 2.0};
  u.size_m = {2.0, 0.5};
  w.shelves = {u};
  return w;
}

// The pixel containing world point (x, y).
cv::Vec3b at(const cv::Mat& img, double x_m, double y_m) {
  return img.at<cv::Vec3b>(kHeaderPx + static_cast<int>((4.0 - y_m) * 50.0),
                           static_cast<int>(x_m * 50.0));
}

bool headerHas(const cv::Mat& img, const cv::Scalar& colour) {
  const cv::Vec3b c = toVec3b(colour);
  for (int v = 0; v < kHeaderPx; ++v)
    for (int u = 0; u < img.cols; ++u)
      if (img.at<cv::Vec3b>(v, u) == c) return true;
  return false;
}

TEST(CliRenderTopView, StoreBlocksScaleAndLegendAtKnownPixels) {
  TopViewContent c;
  c.title = "test store: 1 of 2 blocks collected";
  c.blocks_m = {{1.0, 1.0}, {1.0, 3.0}};
  c.collected = {0};
  c.truth_m = {{2.0, 0.5}, {4.0, 0.5}};
  c.mapped_m = {{4.5, 3.0}};
  const cv::Mat img = drawTopView(store(), c);
  ASSERT_EQ(img.rows, kHeaderPx + 200);
  ASSERT_EQ(img.cols, 1000);
  EXPECT_EQ(at(img, 0.1, 2.0), toVec3b(top_colour::kWall));
  EXPECT_EQ(at(img, 5.0, 1.0), toVec3b(top_colour::kTable));
  EXPECT_EQ(at(img, 3.0, 2.0), toVec3b(top_colour::kShelf));
  EXPECT_EQ(at(img, 3.0, 0.5), toVec3b(top_colour::kTruePath));
  EXPECT_EQ(at(img, 4.5, 3.0), toVec3b(top_colour::kMapped));
  // Collected: a filled disc; missed: a ring around floor colour, so the two differ at a glance.
  EXPECT_EQ(at(img, 1.0, 1.0), toVec3b(top_colour::kCollected));
  EXPECT_EQ(at(img, 1.0, 3.0), toVec3b(top_colour::kFloor));
  EXPECT_EQ(at(img, 1.0 + 7.0 / 50.0, 3.0), toVec3b(top_colour::kMissed));
  // The scale bar in the header: 50 px = 1 m, ending 48 px from the right edge, "1 m" after it.
  for (int u : {img.cols - 98, img.cols - 73, img.cols - 48})
    EXPECT_EQ(img.at<cv::Vec3b>(kScaleBarRowPx, u), toVec3b(colour::kText)) << u;
  EXPECT_EQ(img.at<cv::Vec3b>(kScaleBarRowPx, img.cols - 110), toVec3b(colour::kFree));
  int label_px = 0;
  for (int v = kScaleBarRowPx - 10; v < kScaleBarRowPx + 8; ++v)
    for (int u = img.cols - 42; u < img.cols; ++u)
      label_px += img.at<cv::Vec3b>(v, u) == toVec3b(colour::kText);
  EXPECT_GT(label_px, 10);
  // Title and legend in the header band.
  EXPECT_TRUE(headerHas(img, colour::kText));
  for (const cv::Scalar& s : {top_colour::kWall, top_colour::kTable, top_colour::kCollected,
                              top_colour::kMissed, top_colour::kMapped})
    EXPECT_TRUE(headerHas(img, s));
}

TEST(CliRenderTopView, CollectedBlocksAreThoseOfSuccessfulGraspsThatReachedTheBasket) {
  const std::vector<std::string> events = {
      "10.000 grasp outcome ok: block 3, 0.0100 m from the grasp point",
      "12.000 block in basket",
      "20.000 grasp outcome miss: block 5, 0.0400 m from the grasp point",
      "30.000 grasp outcome ok: block 8, 0.0100 m from the grasp point",  // dropped: no basket
      "40.000 grasp outcome ok: block 7, 0.0100 m from the grasp point",
      "41.000 block in basket"};
  EXPECT_EQ(collectedBlocks(events), (std::set<int>{3, 7}));
  EXPECT_TRUE(collectedBlocks({"1.000 block in basket"}).empty());
}

}  // namespace
}  // namespace ab::cli
