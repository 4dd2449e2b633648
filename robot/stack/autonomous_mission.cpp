// The autonomous pick mission's decisions; see autonomous_mission.hpp.
#include "robot/stack/autonomous_mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "robot/mapping/true_map.hpp"
#include "robot/stack/arm_obstacles.hpp"
#include "robot/stack/pregrasp.hpp"
#include "robot/stack/sensing_schedule.hpp"

namespace ab {
namespace {

// The head's pan axis in base_link (TIAGo URDF: base_link_Torso_joint + head_1_joint, x) and
// the camera's height at full torso lift (tilt axis + the camera's offset above it), for aiming.
constexpr double kPanAxisX_m = 0.128;
constexpr double kCameraZ_m = 1.42;
// A mapped block is refined by frames until it has this many sightings (targets need
// autonomy.min_sightings; the later ones average its position down).
constexpr int kConfirmSightings = 5;
// A close-look sighting is the target when it lies this near the target's mapped position.
constexpr double kLookGate_m = 0.3;
// The shelves' boards and panels as the robot assumes them for its arm's collision checks: the
// plan gives each board's top height, not its thickness; 3 cm is a store shelf's, with margin.
constexpr double kBoardThickness_m = 0.03;
// Solids farther than this from the base (horizontally) are out of the arm's reach; those
// within are grown by kSolidMargin_m for the error of the believed pose.
constexpr double kArmReach_m = 1.5;
constexpr double kSolidMargin_m = 0.015;
// Returns to earlier exploration goals when no frontier is reachable (see explore()).
constexpr int kMaxRecoveries = 3;

std::string fmt(const char* f, double a, double b, double c = 0.0) {
  char s[128];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}

double pathLength(const std::vector<Eigen::Vector2d>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

}  // namespace

AutonomousMission::AutonomousMission(const RobotKnowledge& knowledge, const StackSettings& settings,
                                     double base_height_m, std::uint64_t plan_seed,
                                     std::uint64_t explore_seed, bool keep_plans,
                                     const Components& components)
    : knowledge_(knowledge),
      settings_(settings),
      params_(knowledge.mission.autonomous),
      plan_(knowledge.store),
      base_height_m_(base_height_m),
      rest_head_{knowledge.robot.camera.head_pan_rad, knowledge.robot.camera.head_tilt_rad},
      solids_(worldSolids(plan_, kBoardThickness_m)),
      planner_(knowledge, settings, plan_seed, keep_plans, components),
      explorer_params_(partParams(settings.exploration.params, settings.exploration)),
      explorer_(components.explorers.make("exploration strategy", settings.exploration.strategy,
                                          {knowledge, explorer_params_, explore_seed})),
      follower_(settings.control, knowledge.robot.odometry, components),
      targets_(params_),
      view_(plan_, floorGeometry(plan_, settings.mapping.resolution_m), knowledge.robot.camera,
            params_.view_range_m) {
  tuck_.joints[0] = settings.arm.torso_m;
  for (int i = 0; i < 7; ++i) tuck_.joints[i + 1] = settings.arm.tuck[i];
  tuck_.finger_m = settings.arm.finger_open_m;
  // The robot's own coverage estimate: observed cells of the plan's free space that is
  // reachable from its given start (it knows the plan, not the true map).
  const Pose2& s = knowledge.start;
  reachable_ = reachableFree(planner_.obstacles(), s.x_m, s.y_m);
  for (std::uint8_t r : reachable_) reachable_cells_ += r;
}

double AutonomousMission::coverage(const OccupancyGrid& map) const {
  if (reachable_cells_ == 0) return 1.0;
  const std::vector<std::uint8_t>& seen = map.observedMask();
  std::size_t n = 0;
  for (std::size_t i = 0; i < reachable_.size() && i < seen.size(); ++i)
    n += reachable_[i] & seen[i];
  return static_cast<double>(n) / static_cast<double>(reachable_cells_);
}

bool AutonomousMission::frameCanInform(const Pose2& pose, double pan_rad,
                                       const BlockMap& map) const {
  if (phase_ == Phase::Look) return true;
  if (view_.wouldSee(pose, pan_rad)) return true;
  return blockToConfirmInView(map, pose, pan_rad, knowledge_.robot.camera.hfov_rad,
                              settings_.perception.max_range_m,
                              std::max(kConfirmSightings, params_.min_sightings),
                              [this](int i) { return targets_.status(i) == TargetStatus::Open; });
}

HeadCommand AutonomousMission::lookAt(const Pose2& base, const Eigen::Vector3d& block_m) const {
  const Pose2 local = base.between({block_m.x(), block_m.y(), 0.0});
  const double dx = local.x_m - kPanAxisX_m, dy = local.y_m;
  return {std::atan2(dy, dx), -std::atan2(kCameraZ_m - block_m.z(), std::hypot(dx, dy))};
}

void AutonomousMission::startLeg(const MissionView& view, const std::vector<Eigen::Vector2d>& path,
                                 std::optional<double> heading_rad) {
  std::vector<RoutePoint> route;
  for (std::size_t i = 1; i < path.size(); ++i) route.push_back({{path[i].x(), path[i].y()}});
  if (route.empty()) route.push_back({{path.back().x(), path.back().y()}});
  route.back().stop = true;
  route.back().heading_rad = heading_rad;
  follower_.start(std::move(route), {view.pose.x_m, view.pose.y_m});
  driven_.insert(driven_.end(), path.begin(), path.end());
  leg_deadline_s_ = view.t_s + pathLength(path) / params_.leg_speed_m_s + 30.0;
  phase_ = Phase::Drive;
}

std::optional<std::vector<Eigen::Vector2d>> AutonomousMission::planToPregrasp(
    const MissionView& view, const Pose2& pose) {
  const Eigen::Vector2d here(view.pose.x_m, view.pose.y_m), at(pose.x_m, pose.y_m);
  const auto valid = [this](const Eigen::Vector2d& p) { return planner_.valid(p); };
  const std::optional<Eigen::Vector2d> approach =
      shelfApproachPoint(pose, here, params_.approach_m, valid);
  auto path = planner_.plan(here, approach.value_or(at), view.t_s, "pregrasp");
  if (path && approach) path->push_back(at);  // the last segment, along the front
  return path;
}

bool AutonomousMission::goForBlock(const MissionView& view, std::vector<std::string>& events) {
  const BlockMap& map = view.perception->map();
  const Eigen::Vector2d here(view.pose.x_m, view.pose.y_m);
  // The nearest candidate by straight-line distance to its pre-grasp pose.
  int best = -1;
  Pose2 best_pose;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i : targets_.candidates(map)) {
    const Eigen::Vector3d b = map.blocks()[static_cast<std::size_t>(i)].position_m;
    const ShelfUnit* unit = shelfUnitAt(plan_, b.x(), b.y());
    const auto valid = [this](const Eigen::Vector2d& p) { return planner_.valid(p); };
    const std::optional<Pose2> pose =
        unit ? shelfPregraspPose(b.head<2>(), *unit, params_, valid) : std::nullopt;
    if (!pose) {
      targets_.giveUp(i, map);
      events.push_back(
          fmt("block at (%.3f, %.3f, %.3f) given up: no pre-grasp pose", b.x(), b.y(), b.z()));
      continue;
    }
    const double d = (Eigen::Vector2d(pose->x_m, pose->y_m) - here).norm();
    if (d < best_d) {
      best_d = d;
      best = i;
      best_pose = *pose;
    }
  }
  if (best < 0) return false;
  const Eigen::Vector3d b = map.blocks()[static_cast<std::size_t>(best)].position_m;
  const auto path = planToPregrasp(view, best_pose);
  if (!path) {
    targets_.giveUp(best, map);
    events.push_back(fmt("block at (%.3f, %.3f, %.3f) given up: no path", b.x(), b.y(), b.z()));
    return true;  // decided something; decide again next step
  }
  target_ = best;
  target_m_ = b;
  target_normal_ = shelfFront(*shelfUnitAt(plan_, b.x(), b.y()), b.head<2>()).normal;
  events.push_back(fmt("target block at (%.3f, %.3f, %.3f)", b.x(), b.y(), b.z()));
  startLeg(view, *path, best_pose.yaw_rad);
  return true;
}

ExplorationGoal AutonomousMission::nextGoal(const CellMap& map, const Pose2& pose) {
  try {
    return explorer_->next(map, pose);
  } catch (const std::exception& e) {
    throw std::runtime_error("exploration strategy '" + settings_.exploration.strategy +
                             "': " + e.what());
  }
}

bool AutonomousMission::explore(const MissionView& view, std::vector<std::string>& events) {
  if (!exploring_) return false;
  // Covered when both the lidar map and the camera's view of the shelf fronts reach the goal.
  const double cov = coverage(*view.map), seen = view_.coverage();
  const ExplorationParams& ep = settings_.exploration;
  const bool covered = cov >= ep.coverage_goal && seen >= ep.coverage_goal;
  ExplorationGoal g;
  if (!covered && view.t_s - start_s_ < ep.budget_s)
    g = nextGoal(view_.explorationMap(view.map->cellMap()), view.pose);
  const Eigen::Vector2d here(view.pose.x_m, view.pose.y_m);
  // Frontiers left but none reachable from here (the explorer's reachable space is narrower
  // than the planner's: seen cells only, the wider exploration inflation): back to an earlier
  // exploration goal, which was reachable, and look again from there.
  if (!covered && g.done && g.frontiers > 0 && recoveries_ < kMaxRecoveries && goals_.size() >= 2) {
    const Eigen::Vector2d back =
        goals_[goals_.size() - 2 - static_cast<std::size_t>(recoveries_) % (goals_.size() - 1)];
    ++recoveries_;
    const auto valid_back = planner_.nearestValid(back, BasePlanner::max_start_shift_m);
    if (const auto path =
            valid_back ? planner_.plan(here, *valid_back, view.t_s, "explore") : std::nullopt) {
      events.push_back(fmt("no reachable frontier here: back to (%.2f, %.2f)", back.x(), back.y()));
      target_ = -1;
      startLeg(view, *path, std::nullopt);
      return true;
    }
  }
  if (covered || view.t_s - start_s_ >= ep.budget_s || g.done) {
    exploring_ = false;
    events.push_back(fmt("exploration over: map coverage %.3f, shelf fronts seen %.3f after %.1f s",
                         cov, seen, view.t_s - start_s_) +
                     ", " + std::to_string(g.frontiers) + " frontiers left");
    return false;
  }
  const auto goal = planner_.nearestValid(g.goal_m, BasePlanner::max_start_shift_m);
  goals_.push_back(g.goal_m);
  const auto path = goal ? planner_.plan(here, *goal, view.t_s, "explore") : std::nullopt;
  if (!path) {
    events.push_back(
        fmt("exploration goal (%.2f, %.2f) skipped: no path", g.goal_m.x(), g.goal_m.y()));
    return true;
  }
  target_ = -1;
  events.push_back(fmt("explore to (%.2f, %.2f), coverage %.3f", g.goal_m.x(), g.goal_m.y(), cov) +
                   fmt(", shelf fronts seen %.3f", seen, 0.0));
  startLeg(view, *path, std::nullopt);
  return true;
}

void AutonomousMission::decide(const MissionView& view, std::vector<std::string>& events) {
  const bool collect = !exploring_ || view.t_s - start_s_ >= params_.explore_first_s;
  if (collect && goForBlock(view, events)) return;
  if (explore(view, events)) return;
  // Exploration is over: the remaining targets, then the end.
  if (goForBlock(view, events)) return;
  phase_ = Phase::Finished;
  events.push_back("mission over: " + std::to_string(targets_.collected()) +
                   " blocks believed collected");
}

std::optional<GraspRequest> AutonomousMission::closeLook(const MissionView& view) const {
  const BlockPerception& p = *view.perception;
  const std::vector<BlockSighting>& seen = p.lastSightings();
  const BlockSighting* best = nullptr;
  double best_d = kLookGate_m;
  for (const BlockSighting& s : seen) {
    const double d = (s.position_m - target_m_).norm();
    if (d < best_d) {
      best_d = d;
      best = &s;
    }
  }
  if (!best) return std::nullopt;
  // Relative to the pose the frame was taken from: the base has not moved since.
  const Pose2& at = p.lastPose();
  const Pose2 local = at.between({best->position_m.x(), best->position_m.y(), 0.0});
  GraspRequest r;
  r.block_base_m = {local.x_m, local.y_m, best->position_m.z() - base_height_m_};
  const double c = std::cos(at.yaw_rad), s = std::sin(at.yaw_rad);
  const Eigen::Vector2d into = -target_normal_;  // the approach points into the shelf
  r.approach_base = {c * into.x() + s * into.y(), -s * into.x() + c * into.y(), 0.0};
  // The store's solids within the arm's reach, in base_link at that pose: the grasp machine
  // takes only an arm motion that keeps clear of them (a swing from arm_out can cross the board
  // under the block), and may lower the torso for a low board out of reach at full lift.
  r.obstacles_base = solidsNearBase(solids_, at, base_height_m_, kArmReach_m, kSolidMargin_m);
  r.move_torso = true;
  return r;
}

void AutonomousMission::failAttempt(const MissionView& view, const char* why,
                                    std::vector<std::string>& events, bool move_base) {
  targets_.markFailed(target_, view.perception->map());
  events.push_back(std::string("grasp attempt failed: ") + why);
  if (targets_.status(target_) != TargetStatus::Open) {
    events.push_back("block given up");
    stow(view);
    return;
  }
  if (!move_base) {
    phase_ = Phase::Look;  // try again from where the base stands
    look_start_s_ = view.t_s;
    return;
  }
  // The arm found no way to the block from here: the next attempt stands a little further
  // along the shelf front (alternately back and ahead), after the arm is tucked.
  const int k = targets_.attempts(target_);
  AutonomyParams shifted = params_;
  shifted.block_ahead_m += (k % 2 == 1 ? -0.1 : 0.1) * ((k + 1) / 2);
  const auto valid = [this](const Eigen::Vector2d& p) { return planner_.valid(p); };
  repose_ = shelfPregraspPose(target_m_.head<2>(),
                              *shelfUnitAt(plan_, target_m_.x(), target_m_.y()), shifted, valid);
  stow(view);
}

bool AutonomousMission::driveToRepose(const MissionView& view, std::vector<std::string>& events) {
  const Pose2 goal = *repose_;
  repose_.reset();
  const auto path = planToPregrasp(view, goal);
  if (!path) return false;
  events.push_back(fmt("new pre-grasp pose (%.3f, %.3f, %.3f)", goal.x_m, goal.y_m, goal.yaw_rad));
  startLeg(view, *path, goal.yaw_rad);
  return true;
}

void AutonomousMission::replan(const MissionView& view, std::vector<std::string>& events) {
  if (phase_ != Phase::Drive) return;
  phase_ = Phase::Decide;
  if (++safety_stops_ < settings_.control.safety.stops_per_leg) {
    events.push_back("leg planned again after a safety stop");
    return;
  }
  safety_stops_ = 0;
  events.push_back("leg abandoned after repeated safety stops");
  if (target_ >= 0) targets_.markFailed(target_, view.perception->map());
}

// After a grasp the arm is over the basket: tuck it before the base drives on.
void AutonomousMission::stow(const MissionView& view) {
  phase_ = Phase::Stow;
  stow_start_s_ = view.t_s;
}

MissionOutput AutonomousMission::step(const MissionView& view, std::vector<std::string>& events) {
  MissionOutput out;
  if (start_s_ < 0.0) start_s_ = view.t_s;
  if (view.perception->frames() != frames_seen_) {
    frames_seen_ = view.perception->frames();
    view_.observe(view.perception->lastPose(), view.perception->lastPan_rad());
  }
  switch (phase_) {
    case Phase::Decide:
      decide(view, events);
      out.head = rest_head_;
      break;
    case Phase::Drive: {
      if (view.t_s > leg_deadline_s_) {
        events.push_back("leg abandoned: over its time");
        if (target_ >= 0) targets_.markFailed(target_, view.perception->map());
        phase_ = Phase::Decide;
        break;
      }
      std::string event;
      out.wheels = follower_.step(view.pose, view.measured, knowledge_.control_step_s, &event);
      if (!event.empty()) events.push_back(std::move(event));
      if (follower_.done()) {
        safety_stops_ = 0;
        if (target_ < 0) {
          phase_ = Phase::Decide;
        } else {
          phase_ = Phase::Look;
          look_start_s_ = view.t_s;
          out.head = lookAt(view.pose, target_m_);
          events.push_back("close look");
        }
      }
      break;
    }
    case Phase::Look: {
      out.head = lookAt(view.pose, target_m_);
      const double ready_s = look_start_s_ + params_.look_settle_s;
      if (view.t_s >= ready_s && view.perception->lastFrame_s() >= ready_s) {
        if (const std::optional<GraspRequest> r = closeLook(view)) {
          out.grasp = r;
          closings_before_ = view.grasp_closings;
          phase_ = Phase::Grasp;
          events.push_back(fmt("grasp block at (%.3f, %.3f, %.3f) in base_link",
                               r->block_base_m.x(), r->block_base_m.y(), r->block_base_m.z()));
          break;
        }
      }
      if (view.t_s > ready_s + params_.look_timeout_s)
        failAttempt(view, "block not in view", events);
      break;
    }
    case Phase::Grasp:
      if (view.grasp_closings == closings_before_) {
        failAttempt(view, "no arm motion reached the block", events, true);
      } else if (view.last_grasp_believed) {
        targets_.markCollected(target_, view.perception->map());
        events.push_back("block believed collected");
        stow(view);
      } else {
        failAttempt(view, "gripper closed on nothing", events);
      }
      break;
    case Phase::Stow: {
      out.arm = tuck_;
      double off = 0.0;
      for (std::size_t i = 0; i < tuck_.joints.size(); ++i)
        off = std::max(off, std::abs(view.arm.joints[i] - tuck_.joints[i]));
      // The grasp machine's own move timeout bounds the wait.
      if ((off < settings_.arm.joint_tolerance_rad && !view.arm.moving) ||
          view.t_s - stow_start_s_ > settings_.arm.move_timeout_s) {
        phase_ = Phase::Decide;
        if (repose_ && !driveToRepose(view, events)) {
          targets_.giveUp(target_, view.perception->map());
          events.push_back("block given up: no path to a new pre-grasp pose");
        }
      }
      break;
    }
    case Phase::Finished:
      break;
  }
  return out;
}

}  // namespace ab
