// The mapping, localization and exploration sections of the schema.
#include "robot/mapping/occupancy_grid.hpp"
#include "sim/scenario/fields.hpp"

namespace ab {
namespace {

Check negative() { return {-1e300, 0.0, false, true}; }  // < 0

std::vector<std::string> ruleNames() {
  std::vector<std::string> names;
  for (const MapRuleInfo& r : mapRules()) names.emplace_back(r.name);
  return names;
}

}  // namespace

Table mappingFields(MappingParams& m, LocalizationParams& l, ExplorationParams& e) {
  return {
      boolField("mapping.enabled", m.enabled),
      nameField("mapping.rule", m.rule, ruleNames()),
      realField("mapping.resolution_m", m.resolution_m, closed(0.005, 1.0)),
      realField("mapping.update_min_d_m", m.update_min_d_m, nonNegative()),
      realField("mapping.update_min_a_rad", m.update_min_a_rad, nonNegative()),
      realField("mapping.hit_count.increment", m.hit_count.increment, positive()),
      realField("mapping.hit_count.cap", m.hit_count.cap, positive()),
      realField("mapping.hit_count.threshold", m.hit_count.threshold, nonNegative()),
      realField("mapping.logodds.occ", m.logodds.occ, positive()),
      realField("mapping.logodds.free", m.logodds.free, negative()),
      realField("mapping.logodds.min", m.logodds.min, negative()),
      realField("mapping.logodds.max", m.logodds.max, positive()),
      realField("mapping.logodds.threshold", m.logodds.threshold, anyValue()),

      textField("localization.method", l.method),  // a registered name, checked after parsing
      componentParamsField("localization.params", l.params),
      enumField("localization.map", l.map,
                {{"known", LocalizationMap::Known}, {"built", LocalizationMap::Built}}),
      intField("localization.particles", l.particles, closed(1, 1000000)),
      realField("localization.alpha1", l.alpha1, nonNegative()),
      realField("localization.alpha2", l.alpha2, nonNegative()),
      realField("localization.alpha3", l.alpha3, nonNegative()),
      realField("localization.alpha4", l.alpha4, nonNegative()),
      realField("localization.init_std_xy_m", l.init_std_xy_m, nonNegative()),
      realField("localization.init_std_yaw_rad", l.init_std_yaw_rad, nonNegative()),
      intField("localization.beams", l.beams, closed(1, 100000)),
      realField("localization.sigma_hit_m", l.sigma_hit_m, positive()),
      realField("localization.z_hit", l.z_hit, probability()),
      realField("localization.z_rand", l.z_rand, probability()),
      realField("localization.max_dist_m", l.max_dist_m, positive()),
      realField("localization.update_min_d_m", l.update_min_d_m, nonNegative()),
      realField("localization.update_min_a_rad", l.update_min_a_rad, nonNegative()),
      realField("localization.resample_neff_ratio", l.resample_neff_ratio, probability()),
      realField("localization.recovery_alpha_slow", l.recovery_alpha_slow, probability()),
      realField("localization.recovery_alpha_fast", l.recovery_alpha_fast, probability()),
      realField("localization.recovery_std_xy_m", l.recovery_std_xy_m, nonNegative()),
      realField("localization.recovery_std_yaw_rad", l.recovery_std_yaw_rad, nonNegative()),
      intField("localization.map_refresh_updates", l.map_refresh_updates, closed(1, 1000000)),

      textField("exploration.strategy", e.strategy),  // a registered name, checked after parsing
      componentParamsField("exploration.params", e.params),
      realField("exploration.coverage_goal", e.coverage_goal, {0.0, 1.0, true, true}),
      realField("exploration.budget_s", e.budget_s, positive()),
      realField("exploration.inflation_radius_m", e.inflation_radius_m, nonNegative()),
      intField("exploration.min_frontier_cells", e.min_frontier_cells, closed(1, 1000000)),
      realField("exploration.gain_radius_m", e.gain_radius_m, positive()),
      realField("exploration.min_goal_distance_m", e.min_goal_distance_m, nonNegative()),
  };
}

}  // namespace ab
