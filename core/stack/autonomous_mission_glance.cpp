// The autonomous mission's last look round (see autonomous_mission.hpp): once exploration is over
// and no target is left, the shelf fronts the camera has not seen yet, each driven beside and
// glanced at with the head. The explorer ends when no frontier it can reach is left, which can
// leave a tenth of the fronts unseen, and a block there is never found.
#include <cmath>
#include <cstdio>

#include "core/stack/autonomous_mission.hpp"

namespace ab {
namespace {

// At most this many legs, to a point this far out along the front's normal (tried in order);
// an unseen cell within kViewSkip_m of one already driven to is passed over (a glance from there
// sees over a metre of front either side), and at most kViewPlans plans per decision.
constexpr int kMaxViewLegs = 3;
constexpr double kViewDistances_m[] = {1.2, 0.9, 1.6};
constexpr double kViewSkip_m = 1.0;
constexpr int kViewPlans = 3;
// The glance aims at the fronts' middle height (between the boards).
constexpr double kGlanceZ_m = 0.8;
// A glance ends at the second frame after the head settled (a block is mapped after two
// sightings), or this long after it should have.
constexpr double kGlanceTimeout_s = 2.0;

}  // namespace

bool AutonomousMission::lookAtUnseen(const MissionView& view, std::vector<std::string>& events) {
  if (view_legs_ >= kMaxViewLegs || view.t_s - start_s_ >= knowledge_.exploration.budget_s)
    return false;
  const Eigen::Vector2d here(view.pose.x_m, view.pose.y_m);
  int plans = 0;
  while (const std::optional<ViewCoverage::UnseenFront> f =
             view_.nearestUnseen(here, view_skips_, kViewSkip_m)) {
    view_skips_.push_back(f->center_m);
    for (const double d : kViewDistances_m) {
      const Eigen::Vector2d p = f->center_m + f->normal * d;
      if (!planner_.valid(p)) continue;
      if (plans++ == kViewPlans) return true;  // decide again next step
      const auto path = planner_.plan(here, p, view.t_s, "view");
      if (!path) continue;
      ++view_legs_;
      target_ = -1;
      char s[128];
      std::snprintf(s, sizeof s, "look at the unseen shelf front at (%.2f, %.2f), fronts seen %.3f",
                    f->center_m.x(), f->center_m.y(), view_.coverage());
      events.push_back(s);
      startLeg(view, *path, std::nullopt);
      glance_at_ = Eigen::Vector3d(f->center_m.x(), f->center_m.y(), kGlanceZ_m);
      return true;
    }
  }
  return false;
}

void AutonomousMission::glance(const MissionView& view, MissionOutput& out) {
  out.head = lookAt(view.pose, *glance_at_);
  // The camera takes frames one period apart from the first after the settle.
  const double second_s =
      glance_start_s_ + params_.look_settle_s + 1.0 / knowledge_.robot.camera.rate_hz - 1e-9;
  if ((view.t_s >= second_s && view.perception->lastFrame_s() >= second_s) ||
      view.t_s > second_s + kGlanceTimeout_s)
    phase_ = Phase::Decide;
}

}  // namespace ab
