// The built-in localisers; see localizers.hpp.
#include "robot/stack/localizers.hpp"

#include "robot/mapping/true_map.hpp"

namespace ab {

// Its settings are the localization and mapping sections the stack hands on (their defaults
// when made without them).
MclLocalizer::MclLocalizer(const LocalizerContext& c)
    : start_(c.knowledge.start),
      refresh_every_(c.params.settingsOrDefaults<LocalizationParams>().map_refresh_updates) {
  const RobotKnowledge& k = c.knowledge;
  const LocalizationParams& localization = c.params.settingsOrDefaults<LocalizationParams>();
  if (!k.robot.lidar.present) return;
  mcl_.emplace(localization, k.start, c.seed);
  if (localization.map == LocalizationMap::Known) {
    // The store plan the robot is given (walls, shelves, tables), its boxes' exact faces.
    const double resolution_m = c.params.settingsOrDefaults<MappingParams>().resolution_m;
    mcl_->setMap(k.store, floorGeometry(k.store, resolution_m));
  } else {
    on_built_map_ = true;
  }
}

void MclLocalizer::update(const LocalizerInput& in) {
  odometry_ = in.odometry;
  if (!mcl_) return;
  // The built map's likelihood field is rebuilt every refresh_every_ sweeps added to the map
  // (the filter itself scores nothing until the first rebuild).
  if (on_built_map_ && in.scan && in.map && in.map->updates() - refreshed_at_ >= refresh_every_) {
    mcl_->setMap(in.map->snapshot());
    refreshed_at_ = in.map->updates();
  }
  mcl_->update(in.odometry, in.scan);
}

}  // namespace ab
