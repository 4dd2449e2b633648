// Occupancy grid updates by ray tracing; see occupancy_grid.hpp.
#include "core/mapping/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/mapping/ray_traversal.hpp"

namespace ab {

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry, const MappingParams& params)
    : geometry_(geometry),
      params_(params),
      value_(geometry.cells(), 0.0),
      observed_(geometry.cells(), 0) {}

bool OccupancyGrid::isOccupied(std::size_t i) const {
  return params_.rule == MapRule::Seed ? value_[i] > params_.seed.threshold
                                       : value_[i] > params_.logodds.threshold;
}

void OccupancyGrid::pass(std::size_t i) {
  observed_[i] = 1;
  if (params_.rule == MapRule::LogOdds)
    value_[i] = std::max(params_.logodds.min, value_[i] + params_.logodds.free);
}

void OccupancyGrid::hit(std::size_t i) {
  observed_[i] = 1;
  if (params_.rule == MapRule::Seed)
    value_[i] = std::min(params_.seed.cap, value_[i] + params_.seed.increment);
  else
    value_[i] = std::min(params_.logodds.max, value_[i] + params_.logodds.occ);
}

void OccupancyGrid::integrate(const LidarScan& scan, const Pose2& base_pose) {
  const Pose2 sensor = base_pose.compose({scan.mount_x_m, scan.mount_y_m, 0.0});
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const double r = scan.ranges_m[k];
    if (std::isnan(r) || r < scan.range_min_m) continue;
    const bool is_hit = r <= scan.range_max_m;
    const double reach = is_hit ? r : scan.range_max_m;
    const double a =
        sensor.yaw_rad + scan.angle_min_rad + static_cast<double>(k) * scan.angle_increment_rad;
    const double x1 = sensor.x_m + reach * std::cos(a), y1 = sensor.y_m + reach * std::sin(a);
    const int ex = geometry_.cellX(x1), ey = geometry_.cellY(y1);
    traverseCells(geometry_, sensor.x_m, sensor.y_m, x1, y1, [&](int ix, int iy) {
      if (!geometry_.contains(ix, iy)) return;
      const std::size_t i = geometry_.index(ix, iy);
      if (is_hit && ix == ex && iy == ey)
        hit(i);
      else
        pass(i);
    });
  }
}

CellMap OccupancyGrid::cellMap() const {
  CellMap m;
  m.geometry = geometry_;
  m.cells.resize(value_.size());
  for (std::size_t i = 0; i < value_.size(); ++i)
    m.cells[i] = !observed_[i] ? Cell::Unknown : isOccupied(i) ? Cell::Occupied : Cell::Free;
  return m;
}

BinaryGrid OccupancyGrid::obstacles() const {
  BinaryGrid g;
  g.geometry = geometry_;
  g.occupied.resize(value_.size());
  for (std::size_t i = 0; i < value_.size(); ++i) g.occupied[i] = isOccupied(i) ? 1 : 0;
  return g;
}

}  // namespace ab
