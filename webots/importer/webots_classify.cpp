// Sorting the imported objects and settling the floor; see webots_classify.hpp.
#include "webots/importer/webots_classify.hpp"

#include <cmath>
#include <limits>

#include "robot/api/input_error.hpp"
#include "webots/importer/webots_objects.hpp"

namespace ab {
namespace {

using Eigen::Affine3d;
using Eigen::Vector3d;

// A point strictly inside a box's footprint (grown by `margin`).
bool inFootprint(const Vec2& p, const Vec2& center, const Vec2& size, double yaw_rad,
                 double margin) {
  const double dx = p[0] - center[0], dy = p[1] - center[1];
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return std::abs(c * dx + s * dy) < 0.5 * size[0] + margin &&
         std::abs(-s * dx + c * dy) < 0.5 * size[1] + margin;
}

// Why a target cannot be collected, or "" when it stands on a reachable board inside the store.
std::string unreachableReason(const Block& b, const World& w) {
  const Vec2 p{b.center_m[0], b.center_m[1]};
  if (!w.walls.empty()) {
    // Inside the walls: within the walls' bounding box and in none of them.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double lo_x = kInf, lo_y = kInf, hi_x = -kInf, hi_y = -kInf;
    for (const BoxObstacle& wall : w.walls) {
      const double c = std::abs(std::cos(wall.yaw_rad)), s = std::abs(std::sin(wall.yaw_rad));
      const double hx = 0.5 * (c * wall.size_m[0] + s * wall.size_m[1]);
      const double hy = 0.5 * (s * wall.size_m[0] + c * wall.size_m[1]);
      lo_x = std::min(lo_x, wall.center_m[0] - hx);
      hi_x = std::max(hi_x, wall.center_m[0] + hx);
      lo_y = std::min(lo_y, wall.center_m[1] - hy);
      hi_y = std::max(hi_y, wall.center_m[1] + hy);
    }
    bool inside = p[0] > lo_x && p[0] < hi_x && p[1] > lo_y && p[1] < hi_y;
    for (const BoxObstacle& wall : w.walls)
      inside = inside && !inFootprint(p, wall.center_m, wall.size_m, wall.yaw_rad, 0.0);
    if (!inside) return "outside the walls";
  }
  const double bottom_m = b.center_m[2] - 0.5 * b.size_m;
  for (const ShelfUnit& u : w.shelves) {
    if (!inFootprint(p, u.center_m, u.size_m, u.yaw_rad, kFootprintTolerance_m)) continue;
    for (const double h : u.board_heights_m)
      if (std::abs(bottom_m - h) <= kBoardTolerance_m) {
        if (h <= kMaxReachableBoard_m) return "";
        return "on a board at " + std::to_string(h) + " m, above the arm's reach";
      }
  }
  return "not on a shelf board";
}

}  // namespace

BoxObstacle obstacle(const std::string& name, const Extent& e) {
  const Vector3d c = e.center(), s = e.size();
  BoxObstacle b{name, {c.x(), c.y()}, {s.x(), s.y()}, 0.0, e.hi().z()};
  if (const std::optional<Footprint>& f = e.footprint()) {
    b.size_m = {f->size_x_m, f->size_y_m};
    b.yaw_rad = f->yaw_rad;
  }
  return b;
}

void classifyObjects(const std::vector<FoundObject>& objects_, WebotsImport& out_) {
  for (const FoundObject& o : objects_) {
    const Vector3d c = o.extent.center(), s = o.extent.size();
    const Vec3 center{c.x(), c.y(), c.z()};
    const double largest = s.maxCoeff();
    if (isTargetYellow(o.color) && largest <= kMaxTargetSize_m) {
      const Block block{center, largest};
      const std::string why = unreachableReason(block, out_.world);
      if (why.empty())
        out_.world.blocks.push_back(block);
      else
        out_.unreachable.push_back({block, why});
      continue;
    }
    bool in_shelf = false;
    for (const ShelfUnit& u : out_.world.shelves)
      in_shelf = in_shelf || inFootprint({c.x(), c.y()}, u.center_m, u.size_m, u.yaw_rad, 0.0);
    if (!in_shelf && o.extent.lo().z() <= kBoardTolerance_m) {
      // Standing on the floor: an obstacle the base must drive around.
      out_.world.tables.push_back(obstacle(o.name, o.extent));
    } else {
      // On a board or off the floor: a distractor for the camera, world-axis box.
      out_.world.items.push_back({baseName(o.name), center, {s.x(), s.y(), s.z()}, o.color});
    }
  }
}

void settleFloorAndStart(WebotsImport& out_, int floors_, const std::string& source_,
                         int robot_line_) {
  World& w = out_.world;
  if (floors_ == 0) {
    Extent all;
    const auto add2 = [&all](double x, double y, double hx, double hy) {
      all.addBox(Affine3d::Identity(), Vector3d(x, y, 0.0), Vector3d(2 * hx, 2 * hy, 0.0));
    };
    // A rectangle of `size` turned by `yaw`: its world-axis half extents.
    const auto addTurned = [&add2](const Vec2& c, const Vec2& size, double yaw) {
      const double co = std::abs(std::cos(yaw)), si = std::abs(std::sin(yaw));
      add2(c[0], c[1], 0.5 * (co * size[0] + si * size[1]), 0.5 * (si * size[0] + co * size[1]));
    };
    for (const auto* list : {&w.walls, &w.tables})
      for (const BoxObstacle& b : *list) addTurned(b.center_m, b.size_m, b.yaw_rad);
    for (const ShelfUnit& u : w.shelves) addTurned(u.center_m, u.size_m, u.yaw_rad);
    for (const Block& b : w.blocks)
      add2(b.center_m[0], b.center_m[1], 0.5 * b.size_m, 0.5 * b.size_m);
    for (const Item& i : w.items)
      add2(i.center_m[0], i.center_m[1], 0.5 * i.size_m[0], 0.5 * i.size_m[1]);
    if (out_.has_robot) add2(out_.robot_start.x_m, out_.robot_start.y_m, 0.0, 0.0);
    if (!all.empty()) {
      constexpr double kMargin_m = 1.0;
      const Vector3d lo = all.lo(), hi = all.hi();
      w.floor_center_m = {0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y())};
      w.floor_size_m = {hi.x() - lo.x() + 2 * kMargin_m, hi.y() - lo.y() + 2 * kMargin_m};
      if (!(std::isfinite(w.floor_size_m[0]) && std::isfinite(w.floor_size_m[1])))
        throw InputError(source_, 0, "", "the world's objects span more than a double can hold");
    }
  }
  if (!out_.has_robot) {
    out_.robot_start = {w.floor_center_m[0], w.floor_center_m[1], 0.0};
    return;
  }
  const Pose2& p = out_.robot_start;
  if (std::abs(p.x_m - w.floor_center_m[0]) > 0.5 * w.floor_size_m[0] ||
      std::abs(p.y_m - w.floor_center_m[1]) > 0.5 * w.floor_size_m[1])
    throw InputError(source_, robot_line_, out_.robot_type, "the robot stands outside the floor");
}

}  // namespace ab
