// Localisation and mapping beliefs; see world_model.hpp.
#include "core/stack/world_model.hpp"

#include "core/mapping/true_map.hpp"
#include "core/stack/block_perception.hpp"

namespace ab {

WorldModel::WorldModel(const Scenario& scenario, const Pose2& given_start, std::uint64_t seed)
    : given_start_(given_start), refresh_every_(scenario.localization.map_refresh_updates) {
  const bool lidar = scenario.robot.lidar.enabled;
  const GridGeometry geometry = floorGeometry(scenario.world, scenario.mapping.resolution_m);
  if (lidar && scenario.mapping.enabled) map_.emplace(geometry, scenario.mapping);
  if (lidar && scenario.localization.method == LocalizationMethod::Mcl) {
    mcl_.emplace(scenario.localization, given_start, seed);
    if (scenario.localization.map == LocalizationMap::Known) {
      // The store plan the robot is given (walls, shelves, tables), as a grid.
      mcl_->setMap(rasterizeWorld(storePlan(scenario.world), geometry));
    } else {
      if (!map_) map_.emplace(geometry, scenario.mapping);
      mcl_on_built_map_ = true;
    }
  }
}

void WorldModel::update(const Pose2& odometry_pose, const LidarScan* scan) {
  odometry_ = odometry_pose;
  if (mcl_) {
    if (mcl_on_built_map_ && scan &&
        (!mcl_->hasMap() || mcl_runs_since_refresh_ >= refresh_every_)) {
      if (map_) mcl_->setMap(map_->obstacles());
      mcl_runs_since_refresh_ = 0;
    }
    if (mcl_->update(odometry_pose, scan)) ++mcl_runs_since_refresh_;
  }
  if (map_ && scan) map_->integrate(*scan, pose());
}

Pose2 WorldModel::pose() const { return mcl_ ? mcl_->estimate() : given_start_.compose(odometry_); }

}  // namespace ab
