// Drawing one replay frame; see replay_frame.hpp.
#include "tool/replay_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "analysis/report/replay_json.hpp"
#include "tool/render_canvas.hpp"

namespace ab::cli {
namespace {

const cv::Scalar kBackground{235, 235, 235};
const cv::Scalar kShelf{150, 150, 150};
const cv::Scalar kWall{70, 70, 70};
const cv::Scalar kRoute{0, 170, 0};
const cv::Scalar kTruth{200, 80, 0};
const cv::Scalar kBelief{0, 140, 255};
const cv::Scalar kLidar{60, 60, 230};
const cv::Scalar kBlock{0, 200, 230};
const cv::Scalar kBlockDone{170, 170, 170};
const cv::Scalar kSeen{0, 0, 200};
const cv::Scalar kCollision{0, 0, 255};

void drawBox(TopView& view, const Vec2& c, const Vec2& size, double yaw, const cv::Scalar& col) {
  const cv::RotatedRect rr(cv::Point2f(view.px(c[0], c[1])),
                           cv::Size2f(static_cast<float>(size[0] * kTopViewPxPerM),
                                      static_cast<float>(size[1] * kTopViewPxPerM)),
                           static_cast<float>(-yaw * 180.0 / std::numbers::pi));
  cv::Point2f p[4];
  rr.points(p);
  const std::vector<cv::Point> poly(p, p + 4);
  cv::fillConvexPoly(view.image(), poly, col);
}

const MapSnapshot* snapshotAt(const ReplayRecording& rec, double t_s) {
  const MapSnapshot* at = nullptr;
  for (const MapSnapshot& m : rec.maps)
    if (m.t_s <= t_s + 1e-9) at = &m;
  return at;
}

std::vector<Eigen::Vector2d> pathUntil(const std::vector<ReplayFrame>& frames, std::size_t index,
                                       bool truth) {
  std::vector<Eigen::Vector2d> p;
  for (std::size_t i = 0; i <= index && i < frames.size(); ++i) {
    const Pose2& q = truth ? frames[i].truth : frames[i].belief;
    p.emplace_back(q.x_m, q.y_m);
  }
  return p;
}

void drawRobot(TopView& view, const Pose2& p, const cv::Scalar& col, int thickness) {
  const cv::Point c = view.px(p.x_m, p.y_m);
  const int r = static_cast<int>(0.27 * kTopViewPxPerM);  // TIAGo's base radius
  cv::circle(view.image(), c, r, col, thickness, cv::LINE_AA);
  cv::line(view.image(), c,
           view.px(p.x_m + 0.35 * std::cos(p.yaw_rad), p.y_m + 0.35 * std::sin(p.yaw_rad)), col,
           thickness, cv::LINE_AA);
}

// The head camera's newest frame, as the robot saw it, in the picture's bottom-right corner:
// a third of the picture wide, framed, with the frame's time.
void drawCameraInset(cv::Mat& out, const CameraImage& image) {
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  const int width = std::max(image.width_px, out.cols / 3);
  const int height = width * image.height_px / image.width_px;
  if (width + 8 > out.cols || height + 8 > out.rows) return;
  cv::Mat scaled;
  cv::resize(rgb, scaled, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
  cv::cvtColor(scaled, scaled, cv::COLOR_RGB2BGR);
  const cv::Rect at(out.cols - width - 6, out.rows - height - 6, width, height);
  const cv::Rect border(at.x - 2, at.y - 2, at.width + 4, at.height + 4);
  cv::rectangle(out, border, kWall, cv::FILLED);
  scaled.copyTo(out(at));
  char caption[64];
  std::snprintf(caption, sizeof caption, "head camera, t = %.1f s", image.t_s);
  cv::putText(out, caption, at.tl() + cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

std::size_t replayFrameAt(const EpisodeTrace& trace, double t_s) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < trace.replay.frames.size(); ++i)
    if (trace.replay.frames[i].t_s <= t_s + 1e-9) at = i;
  return at;
}

cv::Mat drawReplayFrame(const ReplayInput& in, std::size_t index) {
  const World& world = in.scenario.world;
  const ReplayRecording& rec = in.trace.replay;
  TopView view(world, kBackground);
  if (rec.frames.empty()) return withHeader(view.image(), "no frames recorded", {});
  const ReplayFrame& f = rec.frames[std::min(index, rec.frames.size() - 1)];
  const MapSnapshot* snap = snapshotAt(rec, f.t_s);
  if (snap && snap->map.geometry.cells() > 0) {
    std::vector<cv::Vec3b> cells;
    for (Cell c : snap->map.cells)
      cells.push_back(toVec3b(c == Cell::Free       ? colour::kFree
                              : c == Cell::Occupied ? colour::kOccupied
                                                    : kBackground));
    paintCells(view, snap->map.geometry, cellImage(snap->map.geometry, cells));
  }
  for (const ShelfUnit& u : world.shelves) drawBox(view, u.center_m, u.size_m, u.yaw_rad, kShelf);
  for (const BoxObstacle& b : world.tables) drawBox(view, b.center_m, b.size_m, b.yaw_rad, kShelf);
  for (const BoxObstacle& b : world.walls) drawBox(view, b.center_m, b.size_m, b.yaw_rad, kWall);

  const Pose2 start = in.trace.truth.empty() ? Pose2{} : in.trace.truth.front().pose;
  drawPolyline(view, routeWorld(in.scenario, start), kRoute, 1);
  for (const PlanTrace& p : in.trace.plans)
    if (p.t_s <= f.t_s) drawPolyline(view, p.plan.smoothed_path_m, colour::kSmoothedPath, 1);
  // The lidar: rays from the sensor's true place to what they hit.
  const Pose2 sensor = f.truth.compose({rec.lidar_mount_x_m, rec.lidar_mount_y_m, 0.0});
  for (std::size_t i = 0; i < f.lidar_m.size(); ++i) {
    if (!std::isfinite(f.lidar_m[i])) continue;
    const double a = sensor.yaw_rad + rec.lidar_angle_min_rad + rec.lidar_angle_step_rad * i;
    cv::line(
        view.image(), view.px(sensor.x_m, sensor.y_m),
        view.px(sensor.x_m + f.lidar_m[i] * std::cos(a), sensor.y_m + f.lidar_m[i] * std::sin(a)),
        kLidar, 1);
  }
  drawPolyline(view, pathUntil(rec.frames, index, true), kTruth, 2);
  drawPolyline(view, pathUntil(rec.frames, index, false), kBelief, 1);
  for (std::size_t b = 0; b < in.blocks.size(); ++b) {
    const bool held = static_cast<int>(b) == f.held_block;
    const cv::Point c = held ? view.px(f.truth.x_m, f.truth.y_m)
                             : view.px(in.blocks[b].center_m[0], in.blocks[b].center_m[1]);
    cv::rectangle(view.image(), c - cv::Point(4, 4), c + cv::Point(4, 4),
                  held ? kBlockDone : kBlock, cv::FILLED);
  }
  if (snap)
    for (const Eigen::Vector2d& s : snap->blocks_seen_m)
      cv::drawMarker(view.image(), view.px(s), kSeen, cv::MARKER_CROSS, 12, 2);
  drawRobot(view, f.belief, kBelief, 1);
  drawRobot(view, f.truth, kTruth, 2);
  // A collision that began within the last second: a red ring around the robot.
  const std::size_t back = std::min<std::size_t>(index, 5);
  if (f.base_collisions > rec.frames[index - back].base_collisions)
    cv::circle(view.image(), view.px(f.truth.x_m, f.truth.y_m),
               static_cast<int>(0.5 * kTopViewPxPerM), kCollision, 3, cv::LINE_AA);

  char title[256];
  std::snprintf(title, sizeof title,
                "config %d episode %d  t = %.1f s  grasp: %s  torso %.2f m  basket %d  "
                "collisions %d  (%s)",
                in.row.config, in.row.episode, f.t_s, f.grasp_state.c_str(),
                f.arm_joints.empty() ? 0.0 : f.arm_joints[0], f.blocks_in_basket, f.base_collisions,
                std::string(statusName(in.row.status)).c_str());
  const LegendEntry legend[] = {{kTruth, "true pose"},
                                {kBelief, "believed pose"},
                                {kLidar, "lidar"},
                                {kRoute, "route"},
                                {colour::kSmoothedPath, "smoothed plans"},
                                {kBlock, "blocks"},
                                {kSeen, "blocks mapped"},
                                {colour::kOccupied, "map: occupied"}};
  cv::Mat out = withHeader(view.image(), title, legend);
  if (f.camera_frame >= 0)
    drawCameraInset(out, rec.camera_frames[static_cast<std::size_t>(f.camera_frame)]);
  // Even width and height for the encoders.
  cv::copyMakeBorder(out, out, 0, out.rows % 2, 0, out.cols % 2, cv::BORDER_CONSTANT,
                     colour::kFree);
  return out;
}

}  // namespace ab::cli
