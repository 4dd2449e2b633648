// Localisation and mapping beliefs; see world_model.hpp.
#include "robot/stack/world_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "robot/mapping/true_map.hpp"

namespace ab {
// The localiser's parameters: its own, its section and the mapping section (the built map's
// resolution) as settings.
static ComponentParams localizerParams(const StackSettings& settings) {
  ComponentParams p = partParams(settings.localization.params, settings.localization);
  p.setSettings(settings.mapping);
  return p;
}

WorldModel::WorldModel(const RobotKnowledge& knowledge, const StackSettings& settings,
                       std::uint64_t seed, const Components& components)
    : given_start_(knowledge.start),
      localizer_name_(settings.localization.method),
      localizer_params_(localizerParams(settings)),
      localizer_(components.localizers.make("localizer", settings.localization.method,
                                            {knowledge, localizer_params_, seed})),
      update_min_d_m_(settings.mapping.update_min_d_m),
      update_min_a_rad_(settings.mapping.update_min_a_rad) {
  const bool lidar = knowledge.robot.lidar.present;
  if (lidar && (settings.mapping.enabled || localizer_->usesBuiltMap()))
    map_.emplace(floorGeometry(knowledge.store, settings.mapping.resolution_m), settings.mapping);
}

void WorldModel::update(const Pose2& odometry_pose, const LidarScan* scan, bool mapping) {
  try {
    localizer_->update({odometry_pose, scan, map_ ? &*map_ : nullptr});
  } catch (const std::exception& e) {
    throw std::runtime_error("localizer '" + localizer_name_ + "': " + e.what());
  }
  if (mapping && map_ && scan && sweepIsNews(pose())) {
    last_mapped_ = pose();
    map_->grid.integrate(*scan, *last_mapped_);
    ++map_->sweeps;
  }
}

bool WorldModel::sweepIsNews(const Pose2& belief) const {
  if (!last_mapped_) return true;
  const Pose2 moved = last_mapped_->between(belief);
  return std::hypot(moved.x_m, moved.y_m) >= update_min_d_m_ ||
         std::abs(moved.yaw_rad) >= update_min_a_rad_;
}

}  // namespace ab
