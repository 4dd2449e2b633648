// The mapping, localization and exploration sections of the schema.
#include "core/scenario/fields.hpp"

namespace ab {

Table mappingFields(MappingParams& m, LocalizationParams& l, ExplorationParams& e) {
  return {
      enumField("mapping.source", m.source,
                {{"lidar", MapSource::Lidar}, {"ground_truth", MapSource::GroundTruth}}),
      enumField("mapping.rule", m.rule, {{"seed", MapRule::Seed}, {"logodds", MapRule::LogOdds}}),
      realField("mapping.resolution_m", m.resolution_m, closed(0.005, 1.0)),

      enumField("localization.method", l.method,
                {{"odometry", LocalizationMethod::Odometry}, {"mcl", LocalizationMethod::Mcl}}),
      intField("localization.particles", l.particles, closed(1, 1000000)),

      enumField("exploration.strategy", e.strategy,
                {{"nearest_frontier", ExplorationKind::NearestFrontier},
                 {"information_gain", ExplorationKind::InformationGain},
                 {"rrt_wander", ExplorationKind::RrtWander}}),
      realField("exploration.coverage_goal", e.coverage_goal, {0.0, 1.0, true, true}),
      realField("exploration.budget_s", e.budget_s, positive()),
  };
}

}  // namespace ab
