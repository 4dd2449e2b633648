// The top-view drawing surface and its helpers; see render_canvas.hpp.
#include "tool/render_canvas.hpp"

#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "robot/api/input_error.hpp"

namespace ab::cli {

cv::Vec3b toVec3b(const cv::Scalar& bgr) {
  return {cv::saturate_cast<std::uint8_t>(bgr[0]), cv::saturate_cast<std::uint8_t>(bgr[1]),
          cv::saturate_cast<std::uint8_t>(bgr[2])};
}

TopView::TopView(const World& world, const cv::Scalar& background)
    : x0_m_(world.floor_center_m[0] - 0.5 * world.floor_size_m[0]),
      y1_m_(world.floor_center_m[1] + 0.5 * world.floor_size_m[1]),
      image_(static_cast<int>(world.floor_size_m[1] * kTopViewPxPerM),
             static_cast<int>(world.floor_size_m[0] * kTopViewPxPerM), CV_8UC3, background) {}

cv::Point TopView::px(double x_m, double y_m) const {
  return {static_cast<int>((x_m - x0_m_) * kTopViewPxPerM),
          static_cast<int>((y1_m_ - y_m) * kTopViewPxPerM)};
}

Eigen::Vector2d TopView::worldAt(int u, int v) const {
  return {x0_m_ + (u + 0.5) / kTopViewPxPerM, y1_m_ - (v + 0.5) / kTopViewPxPerM};
}

void drawShelves(TopView& view, const World& world, const cv::Scalar& colour) {
  for (const ShelfUnit& u : world.shelves) {
    // Image y points down, so a counter-clockwise yaw is a clockwise angle on the picture.
    const cv::RotatedRect rr(cv::Point2f(view.px(u.center_m[0], u.center_m[1])),
                             cv::Size2f(static_cast<float>(u.size_m[0] * kTopViewPxPerM),
                                        static_cast<float>(u.size_m[1] * kTopViewPxPerM)),
                             static_cast<float>(-u.yaw_rad * 180.0 / std::numbers::pi));
    cv::Point2f c[4];
    rr.points(c);
    const std::vector<cv::Point> poly(c, c + 4);
    cv::fillConvexPoly(view.image(), poly, colour);
  }
}

void drawPolyline(TopView& view, std::span<const Eigen::Vector2d> points_m,
                  const cv::Scalar& colour, int thickness) {
  for (std::size_t i = 1; i < points_m.size(); ++i)
    cv::line(view.image(), view.px(points_m[i - 1]), view.px(points_m[i]), colour, thickness);
}

cv::Mat cellImage(const GridGeometry& geometry, const std::vector<cv::Vec3b>& per_cell_bgr) {
  cv::Mat img(geometry.height, geometry.width, CV_8UC3);
  for (int iy = 0; iy < geometry.height; ++iy)
    for (int ix = 0; ix < geometry.width; ++ix)
      img.at<cv::Vec3b>(iy, ix) = per_cell_bgr[geometry.index(ix, iy)];
  return img;
}

void paintCells(TopView& view, const GridGeometry& geometry, const cv::Mat& cell_bgr) {
  // Integer (column, row) source indices per pixel, found with the grid's own cell rule; -1 (off
  // the grid) falls on the transparent border, which leaves the picture's pixel as it was.
  cv::Mat& dst = view.image();
  std::vector<short> col(static_cast<std::size_t>(dst.cols));
  for (int u = 0; u < dst.cols; ++u) {
    const int ix = geometry.cellX(view.worldAt(u, 0).x());
    col[static_cast<std::size_t>(u)] = static_cast<short>(geometry.contains(ix, 0) ? ix : -1);
  }
  cv::Mat map(dst.rows, dst.cols, CV_16SC2);
  for (int v = 0; v < dst.rows; ++v) {
    const int iy = geometry.cellY(view.worldAt(0, v).y());
    const short row = static_cast<short>(geometry.contains(0, iy) ? iy : -1);
    for (int u = 0; u < dst.cols; ++u)
      map.at<cv::Vec2s>(v, u) = {col[static_cast<std::size_t>(u)], row};
  }
  cv::remap(cell_bgr, dst, map, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_TRANSPARENT);
}

void drawNumberedMarker(TopView& view, const Eigen::Vector2d& p_m, int number,
                        const cv::Scalar& colour) {
  const cv::Point c = view.px(p_m);
  cv::circle(view.image(), c, 5, colour, cv::FILLED);
  cv::putText(view.image(), std::to_string(number), c + cv::Point(7, -5), cv::FONT_HERSHEY_SIMPLEX,
              0.45, colour, 1);
}

cv::Mat withHeader(const cv::Mat& panel, const std::string& title,
                   std::span<const LegendEntry> legend) {
  cv::Mat out(panel.rows + kHeaderPx, panel.cols, CV_8UC3, colour::kFree);
  panel.copyTo(out(cv::Rect(0, kHeaderPx, panel.cols, panel.rows)));
  cv::putText(out, title, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, colour::kText, 1);
  int x = 8;
  for (const LegendEntry& e : legend) {
    cv::rectangle(out, cv::Rect(x, 32, 14, 14), e.colour, cv::FILLED);
    cv::rectangle(out, cv::Rect(x, 32, 14, 14), colour::kText, 1);  // white swatches show too
    int baseline = 0;
    const cv::Size size = cv::getTextSize(e.text, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    cv::putText(out, e.text, {x + 20, 44}, cv::FONT_HERSHEY_SIMPLEX, 0.5, colour::kText, 1);
    x += 20 + size.width + 18;
  }
  return out;
}

cv::Mat sideBySide(std::span<const cv::Mat> panels) {
  if (panels.empty()) return {};
  int width = 0;
  for (const cv::Mat& p : panels) width += p.cols;
  width += kPanelGapPx * static_cast<int>(panels.size() - 1);
  cv::Mat out(panels[0].rows, width, CV_8UC3, colour::kFree);
  int x = 0;
  for (const cv::Mat& p : panels) {
    p.copyTo(out(cv::Rect(x, 0, p.cols, p.rows)));
    x += p.cols + kPanelGapPx;
  }
  return out;
}

void writePng(const std::filesystem::path& path, const cv::Mat& bgr) {
  if (!cv::imwrite(path.string(), bgr))
    throw InputError(path.string(), 0, "-o", "cannot write the picture");
}

}  // namespace ab::cli
