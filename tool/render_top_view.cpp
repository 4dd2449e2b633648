// Drawing top_view.png; see render_top_view.hpp.
#include "tool/render_top_view.hpp"

#include <cstdlib>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace ab::cli {
namespace {

void fillBox(TopView& view, const BoxObstacle& box, const cv::Scalar& colour) {
  // Image y points down, so a counter-clockwise yaw is a clockwise angle on the picture.
  const cv::RotatedRect rr(cv::Point2f(view.px(box.center_m[0], box.center_m[1])),
                           cv::Size2f(static_cast<float>(box.size_m[0] * kTopViewPxPerM),
                                      static_cast<float>(box.size_m[1] * kTopViewPxPerM)),
                           static_cast<float>(-box.yaw_rad * 180.0 / std::numbers::pi));
  cv::Point2f c[4];
  rr.points(c);
  const std::vector<cv::Point> poly(c, c + 4);
  cv::fillConvexPoly(view.image(), poly, colour);
}

// A 1 m bar with end ticks and its label at the right end of the legend line (in the header,
// so no wall or shelf hides it; the header has the floor's horizontal scale).
void drawScaleBar(cv::Mat& image) {
  const int length_px = static_cast<int>(kTopViewPxPerM);
  const cv::Point a(image.cols - 48 - length_px, kScaleBarRowPx),
      b(image.cols - 48, kScaleBarRowPx);
  cv::line(image, a, b, colour::kText, 2);
  cv::line(image, a + cv::Point(0, -5), a + cv::Point(0, 5), colour::kText, 2);
  cv::line(image, b + cv::Point(0, -5), b + cv::Point(0, 5), colour::kText, 2);
  cv::putText(image, "1 m", b + cv::Point(8, 5), cv::FONT_HERSHEY_SIMPLEX, 0.5, colour::kText, 1);
}

}  // namespace

std::set<int> collectedBlocks(const std::vector<std::string>& events) {
  static const std::string kGrasp = "grasp outcome ok: block ";
  std::set<int> collected;
  int held = -1;
  for (const std::string& e : events) {
    if (const std::size_t at = e.find(kGrasp); at != std::string::npos)
      held = std::atoi(e.c_str() + at + kGrasp.size());
    else if (e.find("block in basket") != std::string::npos && held >= 0)
      collected.insert(held);
  }
  return collected;
}

cv::Mat drawTopView(const World& world, const TopViewContent& c) {
  TopView view(world, top_colour::kFloor);
  for (const BoxObstacle& w : world.walls) fillBox(view, w, top_colour::kWall);
  for (const BoxObstacle& t : world.tables) fillBox(view, t, top_colour::kTable);
  drawShelves(view, world, top_colour::kShelf);
  drawPolyline(view, c.truth_m, top_colour::kTruePath, 1);
  drawPolyline(view, c.odometry_m, top_colour::kOdometryPath, 1);
  for (std::size_t i = 0; i < c.blocks_m.size(); ++i) {
    const cv::Point p = view.px(c.blocks_m[i]);
    if (c.collected.count(static_cast<int>(i)) > 0)
      cv::circle(view.image(), p, 7, top_colour::kCollected, cv::FILLED);
    else
      cv::circle(view.image(), p, 7, top_colour::kMissed, 2);
  }
  for (const Eigen::Vector2d& m : c.mapped_m)
    cv::drawMarker(view.image(), view.px(m), top_colour::kMapped, cv::MARKER_CROSS, 12, 2);
  const std::vector<LegendEntry> legend = {{top_colour::kWall, "wall"},
                                           {top_colour::kShelf, "shelf"},
                                           {top_colour::kTable, "table"},
                                           {top_colour::kTruePath, "true path"},
                                           {top_colour::kOdometryPath, "odometry"},
                                           {top_colour::kCollected, "block collected"},
                                           {top_colour::kMissed, "block missed"},
                                           {top_colour::kMapped, "block as mapped"}};
  cv::Mat picture = withHeader(view.image(), c.title, legend);
  drawScaleBar(picture);
  return picture;
}

}  // namespace ab::cli
