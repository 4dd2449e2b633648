// The built-in smoothers as registry entries; see builtin_smoothers.hpp.
#include "robot/planning/builtin_smoothers.hpp"

#include <memory>

#include "robot/planning/smoothing.hpp"

namespace ab {
namespace {

using Method = std::vector<Eigen::Vector2d> (*)(const BinaryGrid&,
                                                const std::vector<Eigen::Vector2d>&,
                                                const PlannerParams&, std::uint32_t,
                                                CheckCounters&);

// One of smoothing.hpp's methods on the planner's space, its checks counted per path.
class MethodSmoother final : public PathSmoother {
 public:
  MethodSmoother(const SmootherContext& k, Method method)
      : cspace_(k.cspace), planner_(k.params.settingsOrDefaults<PlannerParams>()), method_(method) {}

  SmoothedPath smooth(const std::vector<Eigen::Vector2d>& path_m, std::uint64_t seed) override {
    SmoothedPath out;
    if (!method_) {
      out.path_m = path_m;
      return out;
    }
    CheckCounters counters;
    // The plan's simplifier seed is 32 bits (PlanSeeds::simplifier): the cast keeps it whole.
    out.path_m = method_(cspace_, path_m, planner_, static_cast<std::uint32_t>(seed), counters);
    out.collision_checks = counters.total();
    return out;
  }

 private:
  const BinaryGrid& cspace_;
  PlannerParams planner_;
  Method method_;
};

SmootherTable::Entry entry(const char* name, const char* summary, Method method) {
  return {name, summary, {}, [method](const SmootherContext& k) {
            return std::make_unique<MethodSmoother>(k, method);
          }};
}

}  // namespace

void addBuiltinSmoothers(SmootherTable& table) {
  table.add(entry("none", "the planner's path as it is", nullptr));
  table.add(entry("shortcut",
                  "OMPL's reduceVertices then shortcutPath on the path interpolated every 4 "
                  "cells (planner.smoother_steps)",
                  &shortcutSmooth));
  table.add(
      entry("bspline", "OMPL's smoothBSpline (planner.bspline_steps passes)", &bsplineSmooth));
  table.add(entry("goal_progress",
                  "the reference project's: drops a waypoint that brings the path no closer to "
                  "the goal when the segment skipping it is free",
                  &goalProgressSmooth));
}

// Immutable once made (thread-safe initialisation of a constant table).
const SmootherTable& builtinSmoothers() {
  static const SmootherTable table = [] {
    SmootherTable t;
    addBuiltinSmoothers(t);
    return t;
  }();
  return table;
}

}  // namespace ab
