// The top view of one episode (`aislebench render`, top_view.png): the store's walls, tables and
// shelves, the true and the odometry path, every block marked as collected or missed, where the
// robot mapped blocks, a title, a legend and a 1 m scale bar.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <set>
#include <string>
#include <vector>

#include "sim/scenario/world.hpp"
#include "tool/render_canvas.hpp"

namespace ab::cli {

// Colours of the top view, named so the legend and the tests agree with the picture.
namespace top_colour {
inline const cv::Scalar kFloor{235, 235, 235};
inline const cv::Scalar kWall{60, 60, 60};
inline const cv::Scalar kShelf{160, 160, 160};
inline const cv::Scalar kTable{60, 110, 160};  // brown
inline const cv::Scalar kTruePath{200, 80, 0};
inline const cv::Scalar kOdometryPath{0, 140, 255};
inline const cv::Scalar kCollected{0, 160, 0};  // filled green disc
inline const cv::Scalar kMissed{0, 0, 220};     // open red ring
inline const cv::Scalar kMapped{200, 0, 200};   // magenta cross
}  // namespace top_colour

// The blocks that reached the basket, from the episode's events: each "block in basket" is the
// block of the last successful grasp ("grasp outcome ok: block N, ...") before it.
std::set<int> collectedBlocks(const std::vector<std::string>& events);

struct TopViewContent {
  std::string title;
  std::vector<Eigen::Vector2d> truth_m, odometry_m;
  std::vector<Eigen::Vector2d> blocks_m;  // every block's true centre, by block index
  std::set<int> collected;
  std::vector<Eigen::Vector2d> mapped_m;  // where the robot believes blocks are
};

// The row of the header band the 1 m scale bar is drawn on, ending 48 px from the right edge.
inline constexpr int kScaleBarRowPx = 39;

// The picture: the floor at kTopViewPxPerM below a kHeaderPx band with title, legend and scale.
cv::Mat drawTopView(const World& world, const TopViewContent& content);

}  // namespace ab::cli
