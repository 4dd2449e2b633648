// Localisation and mapping beliefs; see world_model.hpp.
#include "core/stack/world_model.hpp"

#include <cmath>

#include "core/mapping/true_map.hpp"
#include "core/stack/block_perception.hpp"

namespace ab {

WorldModel::WorldModel(const RobotKnowledge& knowledge, const Pose2& given_start,
                       std::uint64_t seed)
    : given_start_(given_start),
      refresh_every_(knowledge.localization.map_refresh_updates),
      update_min_d_m_(knowledge.mapping.update_min_d_m),
      update_min_a_rad_(knowledge.mapping.update_min_a_rad) {
  const bool lidar = knowledge.robot.lidar.present;
  const GridGeometry geometry = floorGeometry(knowledge.store, knowledge.mapping.resolution_m);
  if (lidar && knowledge.mapping.enabled) map_.emplace(geometry, knowledge.mapping);
  if (lidar && knowledge.localization.method == LocalizationMethod::Mcl) {
    mcl_.emplace(knowledge.localization, given_start, seed);
    if (knowledge.localization.map == LocalizationMap::Known) {
      // The store plan the robot is given (walls, shelves, tables), its boxes' exact faces.
      mcl_->setMap(knowledge.store, geometry);
    } else {
      if (!map_) map_.emplace(geometry, knowledge.mapping);
      mcl_on_built_map_ = true;
    }
  }
}

void WorldModel::update(const Pose2& odometry_pose, const LidarScan* scan) {
  odometry_ = odometry_pose;
  if (mcl_) {
    // The built map's likelihood field is rebuilt every refresh_every_ sweeps added to the map
    // (the filter itself scores nothing until the first rebuild).
    if (mcl_on_built_map_ && scan && map_ && sweeps_since_refresh_ >= refresh_every_) {
      mcl_->setMap(map_->cellMap());
      sweeps_since_refresh_ = 0;
    }
    mcl_->update(odometry_pose, scan);
  }
  if (map_ && scan && sweepIsNews()) {
    last_mapped_ = pose();
    map_->integrate(*scan, *last_mapped_);
    ++sweeps_since_refresh_;
  }
}

bool WorldModel::sweepIsNews() const {
  if (!last_mapped_) return true;
  const Pose2 moved = last_mapped_->between(pose());
  return std::hypot(moved.x_m, moved.y_m) >= update_min_d_m_ ||
         std::abs(moved.yaw_rad) >= update_min_a_rad_;
}

Pose2 WorldModel::pose() const { return mcl_ ? mcl_->estimate() : given_start_.compose(odometry_); }

}  // namespace ab
