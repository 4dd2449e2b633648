// The reachability analysis of the true blocks; see reach_analysis.hpp.
#include "sim/grading/reach_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>

#include "robot/arm/arm_collision.hpp"
#include "robot/arm/arm_ik.hpp"
#include "robot/arm/arm_params.hpp"
#include "robot/rng/rng.hpp"

namespace ab {
namespace {

std::string fmt(const char* f, double a, double b = 0.0) {
  char s[160];
  std::snprintf(s, sizeof s, f, a, b);
  return s;
}

// The footprint's distance test against a box standing on the floor (centre, size, yaw).
bool discTouchesBox(const Eigen::Vector2d& p, double r, const Vec2& center, const Vec2& size,
                    double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const Eigen::Vector2d d = p - Eigen::Vector2d(center[0], center[1]);
  const double lx = std::abs(c * d.x() + s * d.y()) - 0.5 * size[0];
  const double ly = std::abs(-s * d.x() + c * d.y()) - 0.5 * size[1];
  const double ex = std::max(lx, 0.0), ey = std::max(ly, 0.0);
  return ex * ex + ey * ey < r * r;
}

bool freeBasePose(const World& w, const Eigen::Vector2d& p, double r) {
  const double fx = 0.5 * w.floor_size_m[0], fy = 0.5 * w.floor_size_m[1];
  if (std::abs(p.x() - w.floor_center_m[0]) > fx - r ||
      std::abs(p.y() - w.floor_center_m[1]) > fy - r)
    return false;
  for (const ShelfUnit& u : w.shelves)
    if (discTouchesBox(p, r, u.center_m, u.size_m, u.yaw_rad)) return false;
  for (const BoxObstacle& b : w.tables)
    if (discTouchesBox(p, r, b.center_m, b.size_m, b.yaw_rad)) return false;
  for (const BoxObstacle& b : w.walls)
    if (discTouchesBox(p, r, b.center_m, b.size_m, b.yaw_rad)) return false;
  return true;
}

const ShelfUnit* unitHolding(const World& w, const Block& b) {
  for (const ShelfUnit& u : w.shelves) {
    const double c = std::cos(u.yaw_rad), s = std::sin(u.yaw_rad);
    const double dx = b.center_m[0] - u.center_m[0], dy = b.center_m[1] - u.center_m[1];
    if (std::abs(c * dx + s * dy) <= 0.5 * u.size_m[0] &&
        std::abs(-s * dx + c * dy) <= 0.5 * u.size_m[1])
      return &u;
  }
  return nullptr;
}

// Names for worldSolids()'s boxes, in its order: per shelf unit its boards (board_heights_m
// order), the top, the back panel and the two end panels; then the tables, then the walls.
std::vector<std::string> solidNames(const World& w) {
  std::vector<std::string> names;
  for (const ShelfUnit& u : w.shelves) {
    for (double h : u.board_heights_m) names.push_back(u.name + fmt("'s board at %.2f m", h));
    names.push_back(u.name + "'s top");
    names.push_back(u.name + "'s back panel");
    names.push_back(u.name + "'s end panel");
    names.push_back(u.name + "'s end panel");
  }
  for (const BoxObstacle& b : w.tables) names.push_back(b.name);
  for (const BoxObstacle& b : w.walls) names.push_back(b.name);
  return names;
}

// An upper bound of the distance from arm_1's origin to the grasp point (every link offset
// stretched in one line), for skipping base poses from which the block is surely too far.
double reachBound(const ArmModel& m) {
  double r = m.arm7_to_front.translation().norm() + m.grasp_in_front_m.norm();
  for (int i = 2; i < kArmJointCount; ++i) r += m.joints[i].xyz_m.norm();
  return r;
}

struct Candidate {
  Pose2 pose;
  double score = 0.0;  // smaller first
};

// What one block's search saw across its base poses, for the reason when none worked.
struct Tally {
  double best_error_m = std::numeric_limits<double>::infinity();
  JointVector best_q = JointVector::Zero();
  std::map<std::pair<int, std::string>, int> hits;  // (solid, link) → grasp configurations
  int approach_unreachable = 0;
};

std::string limitingJoints(const ArmModel& m, const JointVector& q) {
  std::string out;
  for (int i = 0; i < kArmJointCount; ++i) {
    const JointSpec& j = m.joints[i];
    const double tol = 1e-6;
    const bool lo = q[i] <= j.lower + tol, hi = q[i] >= j.upper - tol;
    if (!lo && !hi) continue;
    out +=
        (out.empty() ? "" : ", ") + j.name + (hi ? " at its upper limit" : " at its lower limit");
    out += fmt(j.prismatic ? " (%.2f m)" : " (%.2f rad)", hi ? j.upper : j.lower);
  }
  return out.empty() ? "no joint at a limit (the wrist cannot hold the approach)" : out;
}

}  // namespace

ReachOptions reachOptions(const Scenario& sc) {
  ReachOptions o;
  o.footprint_radius_m = sc.robot.base.footprint_radius_m;
  o.board_thickness_m = sc.arm_physics.board_thickness_m;
  o.finger_open_m = sc.arm.finger_open_m;
  o.approach_m = sc.arm.pre_grasp_offset_m;
  o.approach_steps = sc.arm.approach_steps;
  return o;
}

std::vector<BlockReach> analyseReach(const World& world, const ArmModel& model,
                                     const ReachOptions& o) {
  const std::vector<SolidBox> solids = worldSolids(world, o.board_thickness_m);
  const std::vector<std::string> names = solidNames(world);
  const double bound = reachBound(model);
  const ArmParams presets;
  JointVector seed_q = JointVector::Zero();
  seed_q[0] = model.joints[0].upper;
  for (int i = 0; i < 7; ++i) seed_q[i + 1] = presets.arm_out[i];
  // arm_1's origin at the lowest torso; the lift moves it straight up.
  JointVector low = seed_q;
  low[0] = model.joints[0].lower;
  const Eigen::Vector3d shoulder0 = forwardKinematics(model, low).link[1].translation();
  const double lift = model.joints[0].upper - model.joints[0].lower;
  IkOptions ik;
  ik.move_torso = true;
  ik.restarts = o.ik_restarts;

  std::vector<BlockReach> out;
  for (std::size_t bi = 0; bi < world.blocks.size(); ++bi) {
    const Block& block = world.blocks[bi];
    BlockReach res;
    const ShelfUnit* unit = unitHolding(world, block);
    if (!unit) {
      res.verdict = ReachVerdict::NotOnShelf;
      res.reason = "not on a shelf unit";
      out.push_back(res);
      continue;
    }
    res.shelf = unit->name;
    const Eigen::Vector2d n(std::cos(unit->front_yaw_rad), std::sin(unit->front_yaw_rad));
    const Eigen::Vector2d t(-n.y(), n.x());
    const Eigen::Vector2d bxy(block.center_m[0], block.center_m[1]);
    const Eigen::Vector2d uc(unit->center_m[0], unit->center_m[1]);
    const double cu = std::cos(unit->yaw_rad), su = std::sin(unit->yaw_rad);
    const double extent = 0.5 * (std::abs(n.dot(Eigen::Vector2d(cu, su))) * unit->size_m[0] +
                                 std::abs(n.dot(Eigen::Vector2d(-su, cu))) * unit->size_m[1]);
    res.depth_m = extent - (bxy - uc).dot(n);
    const Eigen::Vector2d front = bxy + n * res.depth_m;
    const Eigen::Vector3d block_w(block.center_m[0], block.center_m[1], block.center_m[2]);

    // Every free base pose from which the block is not surely out of reach, most promising
    // (nearest the front, nearest the block along it) first.
    std::vector<Candidate> cands;
    const double tangent_yaw = std::atan2(t.y(), t.x());
    const double pi = std::numbers::pi;
    for (double turn : {0.0, pi, -0.25 * pi, -0.75 * pi, -0.5 * pi}) {
      for (double c = o.clearance_min_m; c <= o.clearance_max_m + 1e-9; c += o.clearance_step_m) {
        for (double a = -o.along_max_m; a <= o.along_max_m + 1e-9; a += o.along_step_m) {
          const Eigen::Vector2d p = front + n * (o.footprint_radius_m + c) + t * a;
          if (!freeBasePose(world, p, o.footprint_radius_m)) continue;
          ++res.poses_free;
          const Pose2 pose{p.x(), p.y(), wrapAngle(tangent_yaw + turn)};
          const Eigen::Vector3d local = baseInWorld(model, pose).inverse() * block_w;
          const Eigen::Vector3d d = local - shoulder0;
          const double dz = d.z() - std::clamp(d.z(), 0.0, lift);
          if (std::hypot(d.x(), d.y(), dz) > bound) continue;
          cands.push_back({pose, c + std::abs(a) + 0.01 * std::abs(turn)});
        }
      }
    }
    std::stable_sort(cands.begin(), cands.end(),
                     [](const Candidate& x, const Candidate& y) { return x.score < y.score; });

    Tally tally;
    bool found = false;
    for (std::size_t ci = 0; ci < cands.size() && !found; ++ci) {
      const Pose2& pose = cands[ci].pose;
      const Eigen::Isometry3d base = baseInWorld(model, pose);
      const Eigen::Vector3d target = base.inverse() * block_w;
      const Eigen::Vector3d a =
          (base.linear().transpose() * Eigen::Vector3d(-n.x(), -n.y(), 0.0)).normalized();
      const Eigen::Vector3d finger0 = Eigen::Vector3d::UnitZ().cross(a).normalized();
      bool any_ik = false;
      for (double sign : {1.0, -1.0}) {
        const Eigen::Vector3d finger = sign * finger0;
        int call = 0;
        auto solve = [&](const Eigen::Vector3d& p, const JointVector& from) {
          const std::uint64_t s =
              splitmix64(splitmix64(splitmix64(bi) ^ ci) ^ static_cast<std::uint64_t>(call++) ^
                         (sign > 0 ? 0u : 0x100u));
          return solveIk(model, IkTarget{p, a, finger}, from, s, ik);
        };
        const IkResult grasp = solve(target, seed_q);
        if (!grasp.reachable) {
          if (grasp.position_error_m < tally.best_error_m) {
            tally.best_error_m = grasp.position_error_m;
            tally.best_q = grasp.q;
          }
          continue;
        }
        any_ik = true;
        // The grasp, then the approach outwards from it, each clear of the store.
        JointVector q = grasp.q;
        bool ok = true;
        for (int k = 0; k <= o.approach_steps && ok; ++k) {
          if (k > 0) {
            const IkResult r = solve(target - (o.approach_m * k / o.approach_steps) * a, q);
            if (!r.reachable) {
              ++tally.approach_unreachable;
              ok = false;
              break;
            }
            q = r.q;
          }
          const std::vector<Capsule> caps =
              armCapsules(model, forwardKinematics(model, q), o.finger_open_m, base);
          if (const auto hit = firstCollision(caps, solids)) {
            ++tally.hits[{hit->solid, caps[static_cast<std::size_t>(hit->capsule)].link}];
            ok = false;
          }
        }
        if (ok) {
          found = true;
          res.base = pose;
          res.q = grasp.q;
          break;
        }
      }
      res.poses_ik += any_ik;
    }

    const std::string where = fmt("%.3f m deep, %.3f m high", res.depth_m, block.center_m[2]);
    if (found) {
      res.verdict = ReachVerdict::Reachable;
      res.reason = "reachable";
    } else if (res.poses_free == 0) {
      res.verdict = ReachVerdict::NoBasePose;
      res.reason = "no free base pose beside " + unit->name + " (" + where + ")";
    } else if (!tally.hits.empty()) {
      const auto worst =
          std::max_element(tally.hits.begin(), tally.hits.end(),
                           [](const auto& x, const auto& y) { return x.second < y.second; });
      res.verdict = ReachVerdict::Collision;
      res.reason = "collision: the " + worst->first.second + " link hits " +
                   names[static_cast<std::size_t>(worst->first.first)] + " (" + where + "; " +
                   std::to_string(res.poses_ik) + " of " + std::to_string(res.poses_free) +
                   " free base poses have a grasp solution, none clear of the shelf)";
    } else if (tally.approach_unreachable > 0) {
      res.verdict = ReachVerdict::OutOfReach;
      res.reason = "out of reach: the grasp itself is solvable but not the straight approach " +
                   fmt("from %.2f m out (", o.approach_m) + where + ")";
    } else {
      res.verdict = ReachVerdict::OutOfReach;
      res.reason = "out of reach (" + where + "): the grasp point stays " +
                   fmt("%.3f m short at best; ", tally.best_error_m) +
                   limitingJoints(model, tally.best_q);
    }
    out.push_back(std::move(res));
  }
  return out;
}

int countReachable(const std::vector<BlockReach>& reach) {
  return static_cast<int>(std::count_if(reach.begin(), reach.end(), [](const BlockReach& r) {
    return r.verdict == ReachVerdict::Reachable;
  }));
}

}  // namespace ab

namespace ab {

std::string reachKey(const World& w, const ReachOptions& o) {
  std::string k;
  auto add = [&k](double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%a,", v);
    k += s;
  };
  auto box = [&](const BoxObstacle& b) {
    for (double v : {b.center_m[0], b.center_m[1], b.size_m[0], b.size_m[1], b.yaw_rad, b.height_m})
      add(v);
  };
  for (double v : {w.floor_size_m[0], w.floor_size_m[1], w.floor_center_m[0], w.floor_center_m[1]})
    add(v);
  for (const ShelfUnit& u : w.shelves) {
    k += u.name + ":";
    for (double v : {u.center_m[0], u.center_m[1], u.size_m[0], u.size_m[1], u.yaw_rad,
                     u.front_yaw_rad, u.height_m})
      add(v);
    for (double h : u.board_heights_m) add(h);
  }
  k += "|tables:";
  for (const BoxObstacle& b : w.tables) box(b);
  k += "|walls:";
  for (const BoxObstacle& b : w.walls) box(b);
  k += "|blocks:";
  for (const Block& b : w.blocks)
    for (double v : {b.center_m[0], b.center_m[1], b.center_m[2], b.size_m}) add(v);
  k += "|options:";
  for (double v :
       {o.footprint_radius_m, o.board_thickness_m, o.finger_open_m, o.approach_m, o.clearance_min_m,
        o.clearance_max_m, o.clearance_step_m, o.along_max_m, o.along_step_m})
    add(v);
  add(o.approach_steps);
  add(o.ik_restarts);
  return k;
}

}  // namespace ab
