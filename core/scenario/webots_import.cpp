// The .wbt -> World conversion; see webots_import.hpp. Geometry of the Webots PROTOs (R2023):
// Wall and Table boxes stand on their translation; a Cabinet's back is at its local x = 0, its
// open front faces local +x, its width (columns) runs along local y and its height along z.
#include "core/scenario/webots_import.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "core/robot/input_error.hpp"
#include "core/scenario/webots_parser.hpp"

namespace ab {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

// A tree of DEF/USE copies can grow exponentially; real worlds stay far below this.
constexpr std::size_t kMaxVisits = 2'000'000;
// Slack for "stands on a board" and "inside the unit's footprint".
constexpr double kBoardTolerance_m = 0.02;
constexpr double kFootprintTolerance_m = 0.01;

double wrapPi(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// A box's long axis is the same line after a half turn: (-pi/2, pi/2].
double wrapHalfTurn(double a) {
  a = std::remainder(a, std::numbers::pi);
  return a <= -std::numbers::pi / 2 ? a + std::numbers::pi : a;
}

double yawOf(const Isometry3d& t) {
  const Eigen::Matrix3d r = t.rotation();
  return std::atan2(r(1, 0), r(0, 0));
}

struct FoundBox {
  Vec3 center{};
  Vec3 size{};
  double yaw_rad = 0.0;
  Vec3 color{};
  std::string name;
};

// "Shelf (column, row, column span, row span)": a horizontal board when the row span is 0 and
// the column span is not. Its top is half an inner thickness above the bottom of `row` (whose
// bottom is the outer frame plus the rows below), as Cabinet.proto places it. Entries the PROTO
// rejects (out of the grid) or that are doors, drawers or vertical dividers give no board.
std::optional<double> boardTop(const std::string& entry, const std::vector<double>& rows,
                               std::size_t columns, double outer, double inner) {
  const std::size_t open = entry.find('(');
  if (open == std::string::npos || entry.substr(0, entry.find_first_of(" (")) != "Shelf")
    return std::nullopt;
  std::vector<double> d;
  std::string_view rest = std::string_view(entry).substr(open + 1);
  for (;;) {
    const std::size_t start = rest.find_first_not_of(" ,)");
    if (start == std::string_view::npos) break;
    rest.remove_prefix(start);
    const std::size_t end = std::min(rest.find_first_of(" ,)"), rest.size());
    double v = 0.0;
    const auto [p, ec] = std::from_chars(rest.data(), rest.data() + end, v);
    if (ec != std::errc() || p != rest.data() + end) return std::nullopt;
    d.push_back(v);
    rest.remove_prefix(end);
  }
  if (d.size() < 4) return std::nullopt;
  const double col = d[0], row = d[1], col_span = d[2], row_span = d[3];
  const double n_rows = static_cast<double>(rows.size());
  const double n_cols = static_cast<double>(columns);
  if (!(col >= 1 && col <= n_cols && row >= 1 && row <= n_rows && col_span >= 1 &&
        col + col_span - 1 <= n_cols && row_span == 0 && row == std::floor(row)))
    return std::nullopt;
  double below = 0.0;
  for (std::size_t i = 0; i + 1 < static_cast<std::size_t>(row); ++i) below += rows[i];
  return below + outer + 0.5 * inner;
}

class Importer {
 public:
  Importer(const WbtDocument& doc, const std::string& source) : doc_(doc), source_(source) {}

  WebotsImport run() {
    out_.header = doc_.header;
    out_.nodes = doc_.node_count;
    out_.externprotos = doc_.externprotos.size();
    for (const WbtNode* n : doc_.roots) visit(*n, Isometry3d::Identity(), "");
    classifyBoxes();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const WbtNode& n, const std::string& field,
                         const std::string& what) const {
    const WbtValue* v = n.field(field);
    throw InputError(source_, v ? v->line : n.line, n.type + "." + field, what);
  }

  // `count` numbers, or `fallback` when the field is absent.
  std::vector<double> numbers(const WbtNode& n, const std::string& field, std::size_t count,
                              std::vector<double> fallback) const {
    const WbtValue* v = n.field(field);
    if (!v) return fallback;
    if (v->numbers.size() != count)
      fail(n, field,
           "expected " + std::to_string(count) + " numbers, got " +
               std::to_string(v->numbers.size()));
    for (const double x : v->numbers)
      if (!std::isfinite(x)) fail(n, field, "not a finite number");
    return v->numbers;
  }

  std::vector<double> positiveList(const WbtNode& n, const std::string& field,
                                   std::vector<double> fallback) const {
    const WbtValue* v = n.field(field);
    if (!v) return fallback;
    for (const double x : v->numbers)
      if (!std::isfinite(x) || x <= 0.0) fail(n, field, "every entry must be a positive number");
    return v->numbers;
  }

  Vec3 positive3(const WbtNode& n, const std::string& field, Vec3 fallback) const {
    const std::vector<double> v = numbers(n, field, 3, {fallback[0], fallback[1], fallback[2]});
    if (v[0] <= 0.0 || v[1] <= 0.0 || v[2] <= 0.0) fail(n, field, "sizes must be positive");
    return {v[0], v[1], v[2]};
  }

  double positive(const WbtNode& n, const std::string& field, double fallback) const {
    const double v = numbers(n, field, 1, {fallback})[0];
    if (v <= 0.0) fail(n, field, "must be positive");
    return v;
  }

  std::string text(const WbtNode& n, const std::string& field, std::string fallback) const {
    const WbtValue* v = n.field(field);
    return v && !v->strings.empty() ? v->strings.front() : fallback;
  }

  const WbtNode* child(const WbtNode& n, const std::string& field) const {
    const WbtValue* v = n.field(field);
    return v && !v->nodes.empty() ? v->nodes.front() : nullptr;
  }

  // translation + rotation (axis x y z, angle) of a node, relative to its parent.
  Isometry3d local(const WbtNode& n) const {
    const std::vector<double> t = numbers(n, "translation", 3, {0, 0, 0});
    const std::vector<double> r = numbers(n, "rotation", 4, {0, 0, 1, 0});
    Isometry3d pose = Isometry3d::Identity();
    pose.translate(Vector3d(t[0], t[1], t[2]));
    const Vector3d axis(r[0], r[1], r[2]);
    if (axis.norm() > 0.0)
      pose.rotate(Eigen::AngleAxisd(r[3], axis.normalized()));
    else if (r[3] != 0.0)
      fail(n, "rotation", "the rotation axis has length zero");
    return pose;
  }

  static bool isRobot(const std::string& type) {
    return type == "Robot" || type.starts_with("Tiago") || type.starts_with("TIAGo");
  }

  void visit(const WbtNode& n, const Isometry3d& parent, const std::string& solid_name) {
    if (++visits_ > kMaxVisits)
      throw InputError(source_, n.line, "", "too many node instances (DEF/USE copies)");
    const std::string& type = n.type;
    if (type == "Wall")
      return out_.world.walls.push_back(standingBox(n, parent * local(n), {0.2, 1.0, 2.4}, "wall"));
    if (type == "Cabinet") return cabinet(n, parent * local(n));
    if (type == "Table")
      return out_.world.tables.push_back(
          standingBox(n, parent * local(n), {1.8, 1.0, 0.74}, "table"));
    if (type == "Floor") return floor(n, parent * local(n));
    if (type == "Shape") return shape(n, parent, solid_name);
    if (isRobot(type)) {
      // The first robot is the one the benchmark drives; its own shapes are not store objects.
      if (!out_.has_robot) {
        const Isometry3d pose = parent * local(n);
        out_.has_robot = true;
        out_.robot_type = type;
        out_.robot_start = {pose.translation().x(), pose.translation().y(), yawOf(pose)};
      }
      return;
    }
    const bool solid = type == "Solid";
    if (solid || type == "Transform" || type == "Pose" || type == "Group") {
      const Isometry3d pose = type == "Group" ? parent : parent * local(n);
      const std::string name = solid ? text(n, "name", "solid") : solid_name;
      if (const WbtValue* children = n.field("children"))
        for (const WbtNode* c : children->nodes) visit(*c, pose, name);
      return;
    }
    ++out_.skipped[type];
  }

  // Wall and Table: a box of `size` (x, y, height) standing on the node's origin.
  BoxObstacle standingBox(const WbtNode& n, const Isometry3d& pose, Vec3 default_size,
                          const std::string& default_name) const {
    const Vec3 size = positive3(n, "size", default_size);
    return {text(n, "name", default_name),
            {pose.translation().x(), pose.translation().y()},
            {size[0], size[1]},
            wrapPi(yawOf(pose)),
            size[2]};
  }

  void floor(const WbtNode& n, const Isometry3d& pose) {
    const std::vector<double> size = numbers(n, "size", 2, {10.0, 10.0});
    if (size[0] <= 0.0 || size[1] <= 0.0) fail(n, "size", "sizes must be positive");
    const double yaw = yawOf(pose);
    // The axis-aligned extent of the (maybe rotated) floor; several floors: their union.
    const double hx = 0.5 * (std::abs(std::cos(yaw)) * size[0] + std::abs(std::sin(yaw)) * size[1]);
    const double hy = 0.5 * (std::abs(std::sin(yaw)) * size[0] + std::abs(std::cos(yaw)) * size[1]);
    double lo_x = pose.translation().x() - hx, hi_x = pose.translation().x() + hx;
    double lo_y = pose.translation().y() - hy, hi_y = pose.translation().y() + hy;
    if (floors_++ > 0) {
      const World& w = out_.world;
      lo_x = std::min(lo_x, w.floor_center_m[0] - 0.5 * w.floor_size_m[0]);
      hi_x = std::max(hi_x, w.floor_center_m[0] + 0.5 * w.floor_size_m[0]);
      lo_y = std::min(lo_y, w.floor_center_m[1] - 0.5 * w.floor_size_m[1]);
      hi_y = std::max(hi_y, w.floor_center_m[1] + 0.5 * w.floor_size_m[1]);
    }
    out_.world.floor_center_m = {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)};
    out_.world.floor_size_m = {hi_x - lo_x, hi_y - lo_y};
  }

  void cabinet(const WbtNode& n, const Isometry3d& pose) {
    const double depth = positive(n, "depth", 0.5);
    const double inner = positive(n, "innerThickness", 0.02);
    const double outer = positive(n, "outerThickness", 0.03);
    const std::vector<double> rows = positiveList(n, "rowsHeights", {0.24, 0.2, 0.2, 0.4, 0.4});
    const std::vector<double> cols = positiveList(n, "columnsWidths", {0.4, 0.17, 0.17});
    const WbtValue* layout_field = n.field("layout");
    const std::vector<std::string> layout =
        layout_field ? layout_field->strings
                     : std::vector<std::string>{"Shelf (1, 5, 3, 0)", "Shelf (1, 4, 3, 0)",
                                                "Shelf (1, 3, 3, 0)", "Shelf (1, 2, 3, 0)"};
    double width = 2.0 * outer, height = 2.0 * outer;
    for (const double c : cols) width += c;
    for (const double r : rows) height += r;

    ShelfUnit unit;
    unit.name = text(n, "name", "cabinet");
    const Vector3d center = pose * Vector3d(0.5 * depth, 0.0, 0.0);
    unit.center_m = {center.x(), center.y()};
    unit.size_m = {width, depth};  // the unit's own x is its long side (the cabinet's local y)
    const double yaw = yawOf(pose);
    unit.yaw_rad = wrapHalfTurn(yaw + std::numbers::pi / 2);
    unit.front_yaw_rad = wrapPi(yaw);
    unit.height_m = height;
    for (const std::string& entry : layout)
      if (const std::optional<double> top = boardTop(entry, rows, cols.size(), outer, inner))
        unit.board_heights_m.push_back(pose.translation().z() + *top);
    if (unit.board_heights_m.empty())
      unit.board_heights_m.push_back(pose.translation().z() + outer);
    std::sort(unit.board_heights_m.begin(), unit.board_heights_m.end());
    unit.board_heights_m.erase(
        std::unique(unit.board_heights_m.begin(), unit.board_heights_m.end()),
        unit.board_heights_m.end());
    out_.world.shelves.push_back(std::move(unit));
  }

  void shape(const WbtNode& n, const Isometry3d& pose, const std::string& solid_name) {
    const WbtNode* geometry = child(n, "geometry");
    if (!geometry) return;
    if (geometry->type != "Box") {
      ++out_.skipped[geometry->type];
      return;
    }
    FoundBox box;
    box.size = positive3(*geometry, "size", {2.0, 2.0, 2.0});
    box.center = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
    box.yaw_rad = wrapPi(yawOf(pose));
    box.name = solid_name.empty() ? "box" : solid_name;
    box.color = {1.0, 1.0, 1.0};
    if (const WbtNode* a = child(n, "appearance")) {
      if (a->type == "PBRAppearance") {
        const std::vector<double> c = numbers(*a, "baseColor", 3, {1, 1, 1});
        box.color = {c[0], c[1], c[2]};
      } else if (const WbtNode* m = child(*a, "material"); a->type == "Appearance" && m) {
        const std::vector<double> c = numbers(*m, "diffuseColor", 3, {0.8, 0.8, 0.8});
        box.color = {c[0], c[1], c[2]};
      }
    }
    for (double& c : box.color) c = std::clamp(c, 0.0, 1.0);
    boxes_.push_back(std::move(box));
  }

  void classifyBoxes();

  const WbtDocument& doc_;
  const std::string& source_;
  WebotsImport out_;
  std::vector<FoundBox> boxes_;
  std::size_t visits_ = 0;
  int floors_ = 0;
};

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

void Importer::classifyBoxes() {
  for (const FoundBox& box : boxes_) {
    if (isTargetYellow(box.color)) {
      const Block block{box.center, *std::max_element(box.size.begin(), box.size.end())};
      const std::string why = unreachableReason(block, out_.world);
      if (why.empty())
        out_.world.blocks.push_back(block);
      else
        out_.unreachable.push_back({block, why});
    } else if (box.center[2] - 0.5 * box.size[2] <= kBoardTolerance_m) {
      // Standing on the floor: an obstacle the base must drive around.
      out_.world.tables.push_back({box.name,
                                   {box.center[0], box.center[1]},
                                   {box.size[0], box.size[1]},
                                   box.yaw_rad,
                                   box.center[2] + 0.5 * box.size[2]});
    } else {
      // Anything else off the floor is a distractor for the camera; items are axis-aligned.
      const double c = std::abs(std::cos(box.yaw_rad)), s = std::abs(std::sin(box.yaw_rad));
      out_.world.items.push_back(
          {box.name,
           box.center,
           {c * box.size[0] + s * box.size[1], s * box.size[0] + c * box.size[1], box.size[2]},
           box.color});
    }
  }
}

}  // namespace

bool isTargetYellow(const Vec3& rgb) { return rgb[0] >= 0.8 && rgb[1] >= 0.8 && rgb[2] <= 0.3; }

WebotsImport importWebotsWorld(std::string_view text, const std::string& source) {
  const WbtDocument doc = parseWbt(text, source);
  return Importer(doc, source).run();
}

}  // namespace ab
