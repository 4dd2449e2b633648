// Builds the store's triangles with baked lighting; see scene_mesh.hpp.
#include "sim/camera/scene_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ab {
namespace {

// Light from above, a little from +x and +y: top faces bright, sides distinguishable.
const Eigen::Vector3d kLightDir = Eigen::Vector3d(0.35, 0.25, 0.9).normalized();
constexpr double kAmbient = 0.5;
constexpr double kDiffuse = 0.5;
constexpr double kPanel_m = 0.02;  // thickness of shelf boards, backs and sides

const Vec3 kFloorRgb{0.45, 0.42, 0.40};
const Vec3 kWallRgb{0.85, 0.85, 0.80};
const Vec3 kShelfRgb{0.70, 0.70, 0.72};
const Vec3 kShelfBackRgb{0.55, 0.55, 0.58};
const Vec3 kTableRgb{0.50, 0.35, 0.20};

std::uint8_t toByte(double c) {
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c, 0.0, 1.0)));
}

class MeshBuilder {
 public:
  explicit MeshBuilder(SceneMesh& mesh) : mesh_(mesh) {}

  // A quad a-b-c-d, counter-clockwise seen from the side its normal `n` points to.
  void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
            const Eigen::Vector3d& d, const Eigen::Vector3d& n, const Vec3& rgb, bool emissive,
            std::uint8_t alpha) {
    const double shade = emissive ? 1.0 : kAmbient + kDiffuse * std::max(0.0, n.dot(kLightDir));
    const std::uint8_t col[4] = {toByte(rgb[0] * shade), toByte(rgb[1] * shade),
                                 toByte(rgb[2] * shade), alpha};
    for (const Eigen::Vector3d* p : {&a, &b, &c, &a, &c, &d}) {
      for (int k = 0; k < 3; ++k) mesh_.xyz.push_back(static_cast<float>((*p)[k]));
      mesh_.rgba.insert(mesh_.rgba.end(), col, col + 4);
    }
  }

  // A box: centre, half extents along its own axes, rotated by yaw about z.
  void box(const Eigen::Vector3d& c, const Eigen::Vector3d& half, double yaw_rad, const Vec3& rgb,
           bool emissive = false, std::uint8_t alpha = 0, bool occluder = false) {
    beginPart();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
    // Per face: the normal axis and two tangents ordered so that t1 x t2 = n (outward).
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {-1.0, 1.0}) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero(), t1 = n, t2 = n;
        n[axis] = sign;
        t1[(axis + 1) % 3] = half[(axis + 1) % 3];
        t2[(axis + 2) % 3] = half[(axis + 2) % 3] * sign;
        const Eigen::Vector3d fc = c + r * (n.cwiseProduct(half));
        const Eigen::Vector3d u = r * t1, v = r * t2, wn = r * n;
        quad(fc - u - v, fc + u - v, fc + u + v, fc - u + v, wn, rgb, emissive, alpha);
      }
    }
    MeshPart& part = endPart();
    part.occluder = occluder;
    part.center_m = c;
    part.half_m = half;
    part.yaw_rad = yaw_rad;
  }

  void beginPart() { first_ = mesh_.vertices(); }

  // Closes the part opened by beginPart: the vertices added since, and their bounds.
  MeshPart& endPart() {
    MeshPart& part = mesh_.parts.emplace_back();
    part.first_vertex = first_;
    part.vertex_count = mesh_.vertices() - first_;
    for (std::size_t i = first_; i < mesh_.vertices(); ++i)
      part.bounds_m.extend(Eigen::Map<const Eigen::Vector3f>(&mesh_.xyz[3 * i]).cast<double>());
    return part;
  }

 private:
  std::size_t first_ = 0;
  SceneMesh& mesh_;
};

Eigen::Vector3d v3(double x, double y, double z) { return {x, y, z}; }

void addShelf(MeshBuilder& mb, const ShelfUnit& u) {
  const double c = std::cos(u.yaw_rad), s = std::sin(u.yaw_rad);
  // The open front is the unit's own axis (±x or ±y) nearest to front_yaw_rad.
  const double fx = std::cos(u.front_yaw_rad) * c + std::sin(u.front_yaw_rad) * s;
  const double fy = -std::cos(u.front_yaw_rad) * s + std::sin(u.front_yaw_rad) * c;
  const bool front_on_x = std::abs(fx) >= std::abs(fy);
  const double front_sign = front_on_x ? (fx >= 0 ? 1.0 : -1.0) : (fy >= 0 ? 1.0 : -1.0);
  const int depth_axis = front_on_x ? 0 : 1, length_axis = 1 - depth_axis;
  const double depth = u.size_m[depth_axis], length = u.size_m[length_axis];
  auto local = [&](double along_depth, double along_length, double z, double h_depth,
                   double h_length, double hz) {
    Eigen::Vector2d l, h;
    l[depth_axis] = along_depth;
    l[length_axis] = along_length;
    h[depth_axis] = h_depth;
    h[length_axis] = h_length;
    const Eigen::Vector3d centre(u.center_m[0] + c * l[0] - s * l[1],
                                 u.center_m[1] + s * l[0] + c * l[1], z);
    mb.box(centre, v3(h[0], h[1], hz), u.yaw_rad, kShelfRgb);
  };
  const double t = kPanel_m;
  // Back panel (darker, so the open front reads as a cavity), two sides, bottom, top, boards.
  {
    Eigen::Vector2d l, h;
    l[depth_axis] = -front_sign * (0.5 * depth - 0.5 * t);
    l[length_axis] = 0.0;
    h[depth_axis] = 0.5 * t;
    h[length_axis] = 0.5 * length;
    mb.box(v3(u.center_m[0] + c * l[0] - s * l[1], u.center_m[1] + s * l[0] + c * l[1],
              0.5 * u.height_m),
           v3(h[0], h[1], 0.5 * u.height_m), u.yaw_rad, kShelfBackRgb, false, 0, true);
  }
  for (const double side : {-1.0, 1.0})
    local(0.0, side * (0.5 * length - 0.5 * t), 0.5 * u.height_m, 0.5 * depth, 0.5 * t,
          0.5 * u.height_m);
  local(0.0, 0.0, 0.5 * 2.0 * t, 0.5 * depth, 0.5 * length, t);  // plinth, 0 .. 2t
  local(0.0, 0.0, u.height_m - 0.5 * t, 0.5 * depth, 0.5 * length, 0.5 * t);
  for (const double board : u.board_heights_m)
    local(0.0, 0.0, board - 0.5 * t, 0.5 * depth, 0.5 * length, 0.5 * t);
}

void addFlatBox(MeshBuilder& mb, const BoxObstacle& b, const Vec3& rgb, bool occluder) {
  mb.box(v3(b.center_m[0], b.center_m[1], 0.5 * b.height_m),
         v3(0.5 * b.size_m[0], 0.5 * b.size_m[1], 0.5 * b.height_m), b.yaw_rad, rgb, false, 0,
         occluder);
}

}  // namespace

SceneMesh buildStoreMesh(const World& world, const std::vector<Block>& blocks) {
  if (blocks.size() >= kMaxRenderedBlocks)
    throw std::invalid_argument("buildStoreMesh: at most 254 target blocks can be rendered");
  SceneMesh mesh;
  MeshBuilder mb(mesh);
  // Near, small things first and the large background last: hidden floor and wall fragments then
  // fail the depth test early, which halves llvmpipe's fill work.
  const Vec3 yellow{1.0, 1.0, 0.0};
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = blocks[k];
    const double h = 0.5 * b.size_m;
    mb.box(v3(b.center_m[0], b.center_m[1], b.center_m[2]), v3(h, h, h), 0.0, yellow, true,
           static_cast<std::uint8_t>(k + 1));
  }
  for (const Item& it : world.items)
    mb.box(v3(it.center_m[0], it.center_m[1], it.center_m[2]),
           v3(0.5 * it.size_m[0], 0.5 * it.size_m[1], 0.5 * it.size_m[2]), 0.0, it.color_rgb);
  for (const ShelfUnit& u : world.shelves) addShelf(mb, u);
  for (const BoxObstacle& t : world.tables) addFlatBox(mb, t, kTableRgb, false);
  for (const BoxObstacle& w : world.walls) addFlatBox(mb, w, kWallRgb, true);
  const double hx = 0.5 * world.floor_size_m[0], hy = 0.5 * world.floor_size_m[1];
  const double x0 = world.floor_center_m[0], y0 = world.floor_center_m[1];
  mb.beginPart();
  mb.quad(v3(x0 - hx, y0 - hy, 0), v3(x0 + hx, y0 - hy, 0), v3(x0 + hx, y0 + hy, 0),
          v3(x0 - hx, y0 + hy, 0), v3(0, 0, 1), kFloorRgb, false, 0);
  MeshPart& floor = mb.endPart();
  floor.center_m = v3(x0, y0, 0.0);
  floor.half_m = v3(hx, hy, 0.0);
  return mesh;
}

}  // namespace ab
