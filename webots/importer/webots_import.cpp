// The .wbt -> World conversion; see webots_import.hpp. Every node's translation and full
// axis-angle rotation (and a Transform's scale) compose down the tree; boxes, walls and bounding
// primitives become world-axis extents (webots_extent.hpp). Geometry of the Webots PROTOs
// (R2022b): Wall and Table boxes stand on their translation; a Cabinet's back is at its local
// x = 0, its open front faces local +x, its width (columns) runs along local y and its height
// along z; the object PROTOs are in webots_objects.hpp.
#include "webots/importer/webots_import.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "robot/api/input_error.hpp"
#include "webots/importer/webots_classify.hpp"
#include "webots/importer/webots_extent.hpp"
#include "webots/importer/webots_fields.hpp"
#include "webots/importer/webots_objects.hpp"
#include "webots/importer/webots_parser.hpp"

namespace ab {
namespace {

using Eigen::Affine3d;
using Eigen::Vector3d;

// A tree of DEF/USE copies can grow exponentially; real worlds stay far below this.
constexpr std::size_t kMaxVisits = 2'000'000;
double wrapPi(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// A box's long axis is the same line after a half turn: (-pi/2, pi/2].
double wrapHalfTurn(double a) {
  a = std::remainder(a, std::numbers::pi);
  return a <= -std::numbers::pi / 2 ? a + std::numbers::pi : a;
}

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

class Importer : WbtFieldReader {
 public:
  Importer(const WbtDocument& doc, const std::string& source) : WbtFieldReader(source), doc_(doc) {}

  WebotsImport run() {
    out_.header = doc_.header;
    out_.nodes = doc_.node_count;
    out_.externprotos = doc_.externprotos.size();
    for (const WbtNode* n : doc_.roots) visit(*n, Affine3d::Identity());
    classifyObjects(objects_, out_);
    settleFloorAndStart(out_, floors_, source_, robot_line_);
    return std::move(out_);
  }

 private:
  static bool isRobot(const std::string& type) {
    return type == "Robot" || type.starts_with("Tiago") || type.starts_with("TIAGo");
  }
  static bool isGrouping(const std::string& type) {
    return type == "Transform" || type == "Pose" || type == "Group";
  }

  // Huge but finite numbers can overflow once transforms compose: bad input, not a crash.
  void finite(const WbtNode& n, const Extent& e) const {
    if (!e.empty() && !(e.lo().allFinite() && e.hi().allFinite()))
      throw InputError(source_, n.line, n.type,
                       "position or size out of range (not finite after the transforms)");
  }

  void count(const WbtNode& n) {
    if (++visits_ > kMaxVisits)
      throw InputError(source_, n.line, "", "too many node instances (DEF/USE copies)");
  }

  void visit(const WbtNode& n, const Affine3d& parent) {
    count(n);
    const std::string& type = n.type;
    if (type == "Wall") return standingBox(n, parent * local(n), {0.2, 1.0, 2.4}, "wall", true);
    if (type == "Table") return standingBox(n, parent * local(n), {1.8, 1.0, 0.74}, "table", false);
    if (type == "Cabinet") return cabinet(n, parent * local(n));
    if (type == "Floor") return floor(n, parent * local(n));
    if (type == "Solid") return solid(n, parent * local(n));
    if (type == "Shape") return visibleShape(n, parent, "box");
    if (const ProtoObject* p = findProtoObject(type)) return protoObject(n, *p, parent * local(n));
    if (isRobot(type)) {
      // The first robot is the one the benchmark drives; its own shapes are not store objects.
      if (!out_.has_robot) {
        const Affine3d pose = parent * local(n);
        if (!pose.matrix().allFinite())
          throw InputError(source_, n.line, type, "position out of range (not finite)");
        out_.has_robot = true;
        out_.robot_type = type;
        robot_line_ = n.line;
        out_.robot_line = n.line;
        const auto text = [&n](const char* field) {
          const WbtValue* v = n.field(field);
          return v && !v->strings.empty() ? v->strings.front() : std::string();
        };
        out_.robot_controller = text("controller");
        out_.robot_name = n.field("name") ? text("name") : defaultRobotName(type);
        out_.robot_custom_data = text("customData");
        const WbtValue* supervisor = n.field("supervisor");
        out_.robot_supervisor =
            supervisor && !supervisor->booleans.empty() && supervisor->booleans.front();
        out_.robot_devices = readRobotDevices(n, source_);
        const Eigen::Matrix3d r = pose.linear();
        out_.robot_start = {pose.translation().x(), pose.translation().y(),
                            std::atan2(r(1, 0), r(0, 0))};
      }
      return;
    }
    if (isGrouping(type)) {
      const Affine3d pose = type == "Group" ? parent : parent * local(n);
      if (const WbtValue* children = n.field("children"))
        for (const WbtNode* c : children->nodes) visit(*c, pose);
      return;
    }
    ++out_.skipped[type];
  }

  // Wall and Table: a box of `size` standing on the node's origin along whichever of its own
  // axes the rotation turns upward. Webots' R2022b PROTOs stand along their z; worlds converted
  // from the older y-up convention turn them with rotation -0.577 -0.577 -0.577 -2.094 (local
  // y up, x along world y, z along world x), so size (length, height, thickness) is a wall
  // `thickness` thick along x, `length` along y and `height` tall.
  void standingBox(const WbtNode& n, const Affine3d& pose, Vector3d default_size,
                   const std::string& default_name, bool wall) {
    const Vector3d size = positive3(n, "size", default_size);
    const UpAxis up = upAxis(pose.linear());
    Vector3d center = Vector3d::Zero();
    center[up.axis] = 0.5 * up.sign * size[up.axis];
    Extent e;
    e.addBox(pose, center, size);
    finite(n, e);
    BoxObstacle box = obstacle(text(n, "name", default_name), e);
    (wall ? out_.world.walls : out_.world.tables).push_back(std::move(box));
  }

  void floor(const WbtNode& n, const Affine3d& pose) {
    const std::vector<double> size = numbers(n, "size", 2, {10.0, 10.0});
    if (size[0] <= 0.0 || size[1] <= 0.0) fail(n, "size", "sizes must be positive");
    Extent e;
    e.addBox(pose, Vector3d::Zero(), Vector3d(size[0], size[1], 0.0));
    finite(n, e);
    // Several floors: their union.
    if (floors_++ > 0)
      out_.world_floor.add(e);
    else
      out_.world_floor = e;
    const Vector3d lo = out_.world_floor.lo(), hi = out_.world_floor.hi();
    out_.world.floor_center_m = {0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y())};
    out_.world.floor_size_m = {hi.x() - lo.x(), hi.y() - lo.y()};
  }

  void cabinet(const WbtNode& n, const Affine3d& pose);

  // A Solid: with a boundingObject, one object of the bounding extents; without, each visible
  // Box shape (a Solid without physics may still be seen). Nested Solids are objects of their own.
  void solid(const WbtNode& n, const Affine3d& pose) {
    const std::string name = text(n, "name", "solid");
    if (const WbtNode* bounds = child(n, "boundingObject")) {
      FoundObject o;
      o.name = name;
      bounding(*bounds, pose, o.extent);
      finite(n, o.extent);
      if (!o.extent.empty()) {
        o.color = appearanceColor(n).value_or(texturedColor(name));
        objects_.push_back(std::move(o));
      }
      if (const WbtValue* children = n.field("children"))
        for (const WbtNode* c : children->nodes) nestedSolids(*c, pose);
      return;
    }
    if (const WbtValue* children = n.field("children"))
      for (const WbtNode* c : children->nodes) visibleChildren(*c, pose, name);
  }

  // The children of a Solid with a boundingObject: only Solids inside them are new objects.
  void nestedSolids(const WbtNode& n, const Affine3d& parent) {
    count(n);
    if (n.type == "Solid") return solid(n, parent * local(n));
    if (const ProtoObject* p = findProtoObject(n.type))
      return protoObject(n, *p, parent * local(n));
    if (!isGrouping(n.type)) return;
    const Affine3d pose = n.type == "Group" ? parent : parent * local(n);
    if (const WbtValue* children = n.field("children"))
      for (const WbtNode* c : children->nodes) nestedSolids(*c, pose);
  }

  void visibleChildren(const WbtNode& n, const Affine3d& parent, const std::string& name) {
    count(n);
    if (n.type == "Shape") return visibleShape(n, parent, name);
    if (!isGrouping(n.type)) return visit(n, parent);
    const Affine3d pose = n.type == "Group" ? parent : parent * local(n);
    if (const WbtValue* children = n.field("children"))
      for (const WbtNode* c : children->nodes) visibleChildren(*c, pose, name);
  }

  void visibleShape(const WbtNode& n, const Affine3d& pose, const std::string& name) {
    const WbtNode* geometry = child(n, "geometry");
    if (!geometry) return;
    if (geometry->type != "Box") {
      ++out_.skipped[geometry->type + " (visible shape of a Solid without boundingObject)"];
      return;
    }
    FoundObject o;
    o.name = name;
    o.extent.addBox(pose, Vector3d::Zero(), positive3(*geometry, "size", {0.1, 0.1, 0.1}));
    finite(n, o.extent);
    o.color = shapeColor(n).value_or(texturedColor(name));
    objects_.push_back(std::move(o));
  }

  // The extents of a boundingObject tree: primitives under Shape, Transform, Pose and Group.
  void bounding(const WbtNode& n, const Affine3d& pose, Extent& e) {
    count(n);
    const std::string& t = n.type;
    if (t == "Box") return e.addBox(pose, Vector3d::Zero(), positive3(n, "size", {0.1, 0.1, 0.1}));
    if (t == "Sphere") {
      const double r = positive(n, "radius", 0.1);
      return e.addBox(pose, Vector3d::Zero(), Vector3d::Constant(2.0 * r));
    }
    if (t == "Cylinder" || t == "Capsule") {
      const double r = positive(n, "radius", 0.05), h = positive(n, "height", 0.1);
      return e.addBox(pose, Vector3d::Zero(),
                      Vector3d(2.0 * r, 2.0 * r, t == "Capsule" ? h + 2.0 * r : h));
    }
    if (t == "Shape") {
      if (const WbtNode* g = child(n, "geometry")) bounding(*g, pose, e);
      return;
    }
    if (isGrouping(t)) {
      const Affine3d p = t == "Group" ? pose : pose * local(n);
      if (const WbtValue* children = n.field("children"))
        for (const WbtNode* c : children->nodes) bounding(*c, p, e);
      return;
    }
    ++out_.skipped[t + " (in a boundingObject)"];
  }

  // A Shape's colour: PBRAppearance baseColor, Appearance material diffuseColor, or the
  // baseColor of an appearance PROTO (MattePaint...); none when only a texture gives it.
  std::optional<Vec3> shapeColor(const WbtNode& shape) const {
    const WbtNode* a = child(shape, "appearance");
    if (!a) return std::nullopt;
    if (std::optional<Vec3> c = color(*a, "baseColor")) return c;
    if (a->type == "PBRAppearance") {
      if (child(*a, "baseColorMap")) return std::nullopt;
      return Vec3{1.0, 1.0, 1.0};  // PBRAppearance's default baseColor
    }
    if (a->type == "Appearance") {
      if (const WbtNode* m = child(*a, "material")) {
        if (child(*a, "texture")) return std::nullopt;
        return color(*m, "diffuseColor").value_or(Vec3{0.8, 0.8, 0.8});
      }
    }
    return std::nullopt;
  }

  // The first coloured Shape among a Solid's own children (not inside nested Solids).
  std::optional<Vec3> appearanceColor(const WbtNode& solid) {
    std::optional<Vec3> found;
    const auto search = [&](const auto& self, const WbtNode& n) -> void {
      count(n);
      if (found) return;
      if (n.type == "Shape") {
        found = shapeColor(n);
        return;
      }
      if (!isGrouping(n.type)) return;
      if (const WbtValue* children = n.field("children"))
        for (const WbtNode* c : children->nodes) self(self, *c);
    };
    if (const WbtValue* children = solid.field("children"))
      for (const WbtNode* c : children->nodes) search(search, *c);
    return found;
  }

  void protoObject(const WbtNode& n, const ProtoObject& p, const Affine3d& pose) {
    Vector3d size(p.size_m[0], p.size_m[1], p.size_m[2]);
    if (p.has_size_field) size = positive3(n, "size", size);
    FoundObject o;
    o.name = text(n, "name", std::string(p.name));
    o.extent.addBox(pose, Vector3d(0.0, 0.0, p.origin_at_base ? 0.5 * size.z() : 0.0), size);
    finite(n, o.extent);
    o.color = p.has_color_field ? color(n, "color").value_or(p.color_rgb) : p.color_rgb;
    objects_.push_back(std::move(o));
  }

  const WbtDocument& doc_;
  struct Output : WebotsImport {
    Extent world_floor;
  } out_;
  std::vector<FoundObject> objects_;
  std::size_t visits_ = 0;
  int floors_ = 0;
  int robot_line_ = 0;
};

// A Cabinet (Cabinet.proto): its back at local x = 0, the open front facing local +x, its
// width (columns) along local y centred on the origin, its height along local z. Turned by any
// rotation that keeps its z vertical; a tilted cabinet is not a shelf unit and is skipped.
void Importer::cabinet(const WbtNode& n, const Affine3d& pose) {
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
  const UpAxis up = upAxis(pose.linear());
  if (up.axis != 2 || up.sign < 0.0 || !up.exact) {
    ++out_.skipped["Cabinet (tilted)"];
    return;
  }
  double width = 2.0 * outer, height = 2.0 * outer;
  for (const double c : cols) width += c;
  for (const double r : rows) height += r;

  ShelfUnit unit;
  unit.name = text(n, "name", "cabinet");
  const Vector3d center = pose * Vector3d(0.5 * depth, 0.0, 0.0);
  unit.center_m = {center.x(), center.y()};
  unit.size_m = {width, depth};  // the unit's own x is its long side (the cabinet's local y)
  const Vector3d front = pose.linear() * Vector3d::UnitX();
  const double yaw = std::atan2(front.y(), front.x());
  unit.yaw_rad = wrapHalfTurn(yaw + std::numbers::pi / 2);
  unit.front_yaw_rad = wrapPi(yaw);
  unit.height_m = height;
  for (const std::string& entry : layout)
    if (const std::optional<double> top = boardTop(entry, rows, cols.size(), outer, inner))
      unit.board_heights_m.push_back(pose.translation().z() + *top);
  if (unit.board_heights_m.empty()) unit.board_heights_m.push_back(pose.translation().z() + outer);
  std::sort(unit.board_heights_m.begin(), unit.board_heights_m.end());
  unit.board_heights_m.erase(std::unique(unit.board_heights_m.begin(), unit.board_heights_m.end()),
                             unit.board_heights_m.end());
  Extent check;
  check.addBox(pose, Vector3d(0.5 * depth, 0.0, 0.5 * height), Vector3d(depth, width, height));
  finite(n, check);
  out_.world.shelves.push_back(std::move(unit));
}

}  // namespace

bool isTargetYellow(const Vec3& rgb) {
  return std::abs(rgb[0] - 1.0) <= kYellowTolerance[0] &&
         std::abs(rgb[1] - 1.0) <= kYellowTolerance[1] && rgb[2] <= kYellowTolerance[2];
}

WebotsImport importWebotsWorld(std::string_view text, const std::string& source) {
  const WbtDocument doc = parseWbt(text, source);
  return Importer(doc, source).run();
}

}  // namespace ab
