// The built-in localisers (robot/api/localizer.hpp): "odometry", the given start composed with
// dead reckoning, and "mcl", Monte Carlo localisation (robot/mapping/particle_filter.hpp) on the
// store plan it is given or on the map it builds.
#pragma once

#include <optional>

#include "robot/api/localizer.hpp"
#include "robot/mapping/particle_filter.hpp"

namespace ab {

class OdometryLocalizer final : public Localizer {
 public:
  explicit OdometryLocalizer(const LocalizerContext& c) : start_(c.knowledge.start) {}
  void update(const LocalizerInput& in) override { odometry_ = in.odometry; }
  Pose2 pose() const override { return start_.compose(odometry_); }
  bool correctsOdometry() const override { return false; }

 private:
  Pose2 start_, odometry_;
};

// Without a lidar there is nothing to localise with: it is then dead reckoning alone.
class MclLocalizer final : public Localizer {
 public:
  explicit MclLocalizer(const LocalizerContext& c);
  void update(const LocalizerInput& in) override;
  Pose2 pose() const override { return mcl_ ? mcl_->estimate() : start_.compose(odometry_); }
  bool correctsOdometry() const override { return mcl_.has_value(); }
  bool usesBuiltMap() const override { return on_built_map_; }

 private:
  Pose2 start_, odometry_;
  std::optional<MonteCarloLocalizer> mcl_;
  bool on_built_map_ = false;
  int refresh_every_;
  int refreshed_at_ = 0;  // the map's updates() when the likelihood field was last rebuilt
};

}  // namespace ab
