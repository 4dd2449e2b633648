// Capsule–box collision of the arm against the store; see arm_collision.hpp.
#include "robot/arm/arm_collision.hpp"

#include <algorithm>
#include <cmath>

namespace ab {

SolidBox makeSolidBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_m) {
  const Eigen::Vector3d reach = pose.linear().cwiseAbs() * half_m;
  return {pose, half_m,
          Eigen::AlignedBox3d(pose.translation() - reach, pose.translation() + reach)};
}

double segmentBoxDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const SolidBox& box) {
  const Eigen::Isometry3d inv = box.pose.inverse();
  const Eigen::Vector3d p = inv * a, d = inv * b - p;
  const Eigen::AlignedBox3d local(-box.half_m, box.half_m);
  auto f = [&](double t) { return local.exteriorDistance((p + t * d).eval()); };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);  // 1/φ
  double lo = 0.0, hi = 1.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > 1e-9) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2});
}

bool overlaps(const Capsule& c, const SolidBox& box) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(c.radius_m);
  const Eigen::AlignedBox3d cb(c.a_m.cwiseMin(c.b_m) - r, c.a_m.cwiseMax(c.b_m) + r);
  if (!cb.intersects(box.bounds)) return false;
  return segmentBoxDistance(c.a_m, c.b_m, box) < c.radius_m;
}

namespace {

// A box in a unit's frame (centre x, y along the unit's axes, z from z0 to z1).
SolidBox unitPart(const Eigen::Isometry3d& unit, double x, double y, double hx, double hy,
                  double z0, double z1) {
  Eigen::Isometry3d pose = unit;
  pose.translate(Eigen::Vector3d(x, y, 0.5 * (z0 + z1)));
  return makeSolidBox(pose, Eigen::Vector3d(hx, hy, 0.5 * (z1 - z0)));
}

Eigen::Isometry3d planar(const Vec2& center_m, double yaw_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(center_m[0], center_m[1], 0.0));
  t.rotate(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  return t;
}

SolidBox standing(const BoxObstacle& b) {
  return unitPart(planar(b.center_m, b.yaw_rad), 0, 0, 0.5 * b.size_m[0], 0.5 * b.size_m[1], 0,
                  b.height_m);
}

}  // namespace

std::vector<SolidBox> shelfSolids(const ShelfUnit& u, double t) {
  const Eigen::Isometry3d frame = planar(u.center_m, u.yaw_rad);
  const double hx = 0.5 * u.size_m[0], hy = 0.5 * u.size_m[1];
  std::vector<SolidBox> out;
  for (double h : u.board_heights_m) out.push_back(unitPart(frame, 0, 0, hx, hy, h - t, h));
  out.push_back(unitPart(frame, 0, 0, hx, hy, u.height_m - t, u.height_m));
  // The open front in the unit's own axes; the depth axis is the one it points along.
  const double rel = u.front_yaw_rad - u.yaw_rad;
  const double fx = std::cos(rel), fy = std::sin(rel);
  if (std::abs(fx) >= std::abs(fy)) {
    const double back = (fx > 0 ? -1.0 : 1.0) * (hx - 0.5 * t);
    out.push_back(unitPart(frame, back, 0, 0.5 * t, hy, 0, u.height_m));
    for (double s : {-1.0, 1.0})
      out.push_back(unitPart(frame, 0, s * (hy - 0.5 * t), hx, 0.5 * t, 0, u.height_m));
  } else {
    const double back = (fy > 0 ? -1.0 : 1.0) * (hy - 0.5 * t);
    out.push_back(unitPart(frame, 0, back, hx, 0.5 * t, 0, u.height_m));
    for (double s : {-1.0, 1.0})
      out.push_back(unitPart(frame, s * (hx - 0.5 * t), 0, 0.5 * t, hy, 0, u.height_m));
  }
  return out;
}

std::vector<SolidBox> worldSolids(const StorePlan& world, double board_thickness_m) {
  std::vector<SolidBox> out;
  for (const ShelfUnit& u : world.shelves) {
    const std::vector<SolidBox> parts = shelfSolids(u, board_thickness_m);
    out.insert(out.end(), parts.begin(), parts.end());
  }
  for (const BoxObstacle& b : world.tables) out.push_back(standing(b));
  for (const BoxObstacle& b : world.walls) out.push_back(standing(b));
  return out;
}

Eigen::Isometry3d baseInWorld(const ArmModel& model, const Pose2& base) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(base.x_m, base.y_m, model.base_height_m));
  t.rotate(Eigen::AngleAxisd(base.yaw_rad, Eigen::Vector3d::UnitZ()));
  return t;
}

std::vector<Capsule> armCapsules(const ArmModel& model, const ArmFrames& f, double finger_m,
                                 const Eigen::Isometry3d& base) {
  auto origin = [&](int i) -> Eigen::Vector3d { return base * f.link[i].translation(); };
  auto onFront = [&](double x, double z) -> Eigen::Vector3d {
    return base * (f.front * Eigen::Vector3d(x, 0.0, z));
  };
  std::vector<Capsule> c = {
      {origin(1), origin(2), 0.053, "arm_1"},
      {origin(2), origin(3), 0.053, "arm_2"},
      {origin(3), origin(4), 0.053, "arm_3"},
      {origin(4), origin(5), 0.052, "arm_4"},
      {origin(5), origin(6), 0.057, "arm_5"},
      {origin(7), onFront(0, 0), 0.0253, "wrist"},
      {onFront(0, 0), onFront(0, -0.099), 0.03, "gripper"},
  };
  // Finger plates: 0.0076 m thick, their centre 0.004 m outside the finger joint's position.
  const double x = finger_m + model.finger_inner_offset_m + 0.0038;
  const double z0 = model.grasp_in_front_m.z() + 0.045, z1 = model.finger_tip_z_m;
  c.push_back({onFront(x, z0), onFront(x, z1), 0.02, "finger_right"});
  c.push_back({onFront(-x, z0), onFront(-x, z1), 0.02, "finger_left"});
  return c;
}

std::optional<CollisionHit> firstCollision(const std::vector<Capsule>& capsules,
                                           const std::vector<SolidBox>& solids) {
  for (int i = 0; i < static_cast<int>(capsules.size()); ++i)
    for (int j = 0; j < static_cast<int>(solids.size()); ++j)
      if (overlaps(capsules[i], solids[j])) return CollisionHit{i, j};
  return std::nullopt;
}

}  // namespace ab
