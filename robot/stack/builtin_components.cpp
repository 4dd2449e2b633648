// The built-in components, registered through the same tables a plugin uses; see
// robot/api/components.hpp.
#include "robot/api/components.hpp"
#include "robot/mapping/explorer.hpp"
#include "robot/perception/blob_detector.hpp"
#include "robot/planning/builtin_planners.hpp"
#include "robot/planning/builtin_smoothers.hpp"
#include "robot/stack/bearing_controller.hpp"
#include "robot/stack/builtin_missions.hpp"
#include "robot/stack/builtin_program.hpp"
#include "robot/stack/localizers.hpp"
#include "robot/stack/pursuit_controller.hpp"
#include "webots/host/webots_component.hpp"

namespace ab {
namespace {

// The frontier explorer with one of its goal rules, on the exploration section's settings.
ExplorationTable::Entry explorer(const char* name, const char* summary, FrontierGoal rule) {
  return {name, summary, {}, [rule](const ExplorationContext& k) {
            return std::make_unique<Explorer>(k.params.settingsOrDefaults<ExplorationParams>(), rule,
                                              k.seed);
          }};
}

}  // namespace

Components componentsWithBuiltins() {
  Components c;
  addBuiltinMissions(c.missions);
  c.programs.add(
      {"builtin_stack",
       "the built-in robot software: odometry, lidar map and localiser, vision, "
       "planner, controller and grasp, as the mission and the other sections say",
       {},
       [](const ProgramContext& k) { return std::make_unique<BuiltinStackProgram>(k); }});
  webots::addWebotsProgram(c.programs);
  c.controllers.add({"bearing",
                     "the reference project's turn-then-drive bearing controller "
                     "(control.velocity_matching: its wheel-speed matching fix)",
                     {},
                     [](const ControllerContext& k) {
                       return std::make_unique<BearingController>(
                           k.params.settingsOrDefaults<ControlParams>());
                     }});
  c.controllers.add({"pure_pursuit",
                     "pure pursuit with a speed ramp, slowing to stops and sharp corners",
                     {},
                     [](const ControllerContext& k) {
                       return std::make_unique<PursuitController>(
                           k.params.settingsOrDefaults<ControlParams>(), k.odometry);
                     }});
  addBuiltinPlanners(c.planners);
  addBuiltinSmoothers(c.smoothers);
  addBuiltinDetectors(c.detectors);
  c.localizers.add(
      {"odometry",
       "the given start pose composed with the wheel odometry",
       {},
       [](const LocalizerContext& k) { return std::make_unique<OdometryLocalizer>(k); }});
  c.localizers.add({"mcl",
                    "Monte Carlo localisation on the lidar, against the store plan it is given or "
                    "the map it builds (localization.map, localization.*)",
                    {},
                    [](const LocalizerContext& k) { return std::make_unique<MclLocalizer>(k); }});
  c.explorers.add(explorer("nearest_frontier",
                           "the frontier nearest by path through the space seen free "
                           "(exploration.inflation_radius_m, min_frontier_cells, ...)",
                           FrontierGoal::Nearest));
  c.explorers.add(explorer("information_gain",
                           "the frontier with the most unknown cells within "
                           "exploration.gain_radius_m per metre of path",
                           FrontierGoal::InformationGain));
  c.explorers.add(explorer("rrt_wander",
                           "the reference project's goalless RRT wander: the reachable cell "
                           "nearest to a random point, while a frontier is reachable",
                           FrontierGoal::Wander));
  return c;
}

// Immutable once made (thread-safe initialisation of a constant table, as metricRegistry()).
const Components& builtinComponents() {
  static const Components components = componentsWithBuiltins();
  return components;
}

}  // namespace ab
