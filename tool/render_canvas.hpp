// The drawing surface shared by the top-view pictures of `aislebench render`: the store's floor at
// 50 px per metre, x right, y up, with the helpers that put grids, shelves, paths, markers, titles
// and legends on it, and the colours every picture uses.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "robot/geom/grid_map.hpp"
#include "sim/scenario/world.hpp"

namespace ab::cli {

inline constexpr double kTopViewPxPerM = 50.0;
inline constexpr int kHeaderPx = 56;    // white band above a panel: title line and legend line
inline constexpr int kPanelGapPx = 12;  // white gap between panels side by side

// BGR colours, named once so the panels agree with their legends (and tests can look for them).
namespace colour {
inline const cv::Scalar kFree{255, 255, 255};
inline const cv::Scalar kOccupied{0, 0, 0};
inline const cv::Scalar kUnknown{128, 128, 128};
inline const cv::Scalar kFalseObstacle{0, 0, 255};   // red: built map says obstacle, truth free
inline const cv::Scalar kMissedObstacle{255, 0, 0};  // blue: built map says free, truth obstacle
inline const cv::Scalar kFrontier{0, 165, 255};
inline const cv::Scalar kGoal{255, 0, 255};
inline const cv::Scalar kObstacle{90, 90, 90};     // plans: the map's obstacle cells
inline const cv::Scalar kInflated{205, 205, 205};  // plans: free cells the footprint cannot use
inline const cv::Scalar kTreeEdge{210, 170, 140};
inline const cv::Scalar kRawPath{0, 120, 255};
inline const cv::Scalar kSmoothedPath{200, 60, 0};
inline const cv::Scalar kOptimalPath{0, 160, 0};
inline const cv::Scalar kFailed{0, 0, 255};  // plans without a solution
inline const cv::Scalar kText{0, 0, 0};
}  // namespace colour

cv::Vec3b toVec3b(const cv::Scalar& bgr);

// A picture of the whole floor; px() maps world metres to the pixel that contains them.
class TopView {
 public:
  TopView(const World& world, const cv::Scalar& background);
  cv::Point px(double x_m, double y_m) const;
  cv::Point px(const Eigen::Vector2d& p_m) const { return px(p_m.x(), p_m.y()); }
  // World coordinates of a pixel's centre.
  Eigen::Vector2d worldAt(int u, int v) const;
  cv::Mat& image() { return image_; }
  const cv::Mat& image() const { return image_; }

 private:
  double x0_m_;  // world x of the left edge
  double y1_m_;  // world y of the top edge
  cv::Mat image_;
};

// Shelf units as filled rotated rectangles.
void drawShelves(TopView& view, const World& world, const cv::Scalar& colour);

// Consecutive points joined by straight lines.
void drawPolyline(TopView& view, std::span<const Eigen::Vector2d> points_m,
                  const cv::Scalar& colour, int thickness);

// A colour per grid cell: CV_8UC3, geometry.height rows of geometry.width, row iy = cell row iy.
cv::Mat cellImage(const GridGeometry& geometry, const std::vector<cv::Vec3b>& per_cell_bgr);

// Paints every pixel whose centre lies in a cell of the grid with that cell's colour (pixels
// outside the grid keep theirs).
void paintCells(TopView& view, const GridGeometry& geometry, const cv::Mat& cell_bgr);

// A filled disc with a number beside it.
void drawNumberedMarker(TopView& view, const Eigen::Vector2d& p_m, int number,
                        const cv::Scalar& colour);

struct LegendEntry {
  cv::Scalar colour;
  std::string text;
};

// The panel below a white band with the title and a row of colour swatches with their text.
cv::Mat withHeader(const cv::Mat& panel, const std::string& title,
                   std::span<const LegendEntry> legend);

// Panels of equal height in a row, kPanelGapPx of white between them.
cv::Mat sideBySide(std::span<const cv::Mat> panels);

// A picture file that cannot be written is bad input (the -o directory): InputError.
void writePng(const std::filesystem::path& path, const cv::Mat& bgr);

}  // namespace ab::cli
