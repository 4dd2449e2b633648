// Occupancy grid updates by ray tracing; see occupancy_grid.hpp.
#include "robot/mapping/occupancy_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "robot/mapping/ray_traversal.hpp"

namespace ab {

namespace {

// Calls update(i, hit) for every grid cell each beam of the sweep passes (hit = false) or ends in
// (hit = true), in beam order and along each beam.
// `beams` holds each beam's direction in the sensor frame (see BeamDirections); the beam's
// direction in the grid is that turned by the sensor's yaw: two products per beam instead of a
// sine and a cosine.
template <class Update>
void traceSweep(const GridGeometry& g, const LidarScan& scan, const Pose2& base_pose,
                const BeamDirections& beams, Update update) {
  const Pose2 sensor = base_pose.compose({scan.mount_x_m, scan.mount_y_m, 0.0});
  const double cy = std::cos(sensor.yaw_rad), sy = std::sin(sensor.yaw_rad);
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const double r = scan.ranges_m[k];
    if (std::isnan(r) || r < scan.range_min_m) continue;
    const bool is_hit = r <= scan.range_max_m;
    const double reach = is_hit ? r : scan.range_max_m;
    const double c = beams.cos[k], s = beams.sin[k];
    const double x1 = sensor.x_m + reach * (cy * c - sy * s);
    const double y1 = sensor.y_m + reach * (sy * c + cy * s);
    const int ex = g.cellX(x1), ey = g.cellY(y1);
    // The end cell is hit wherever the walk meets it: in rare rounding cases that is before its
    // last visit too.
    const std::size_t hit_at = is_hit && g.contains(ex, ey) ? g.index(ex, ey) : kNone;
    traverseGridCells(g, sensor.x_m, sensor.y_m, x1, y1,
                      [&](std::size_t i) { update(i, i == hit_at); });
  }
}

std::uint64_t hitCountSweep(const GridGeometry& g, const LidarScan& scan, const Pose2& base_pose,
                            const BeamDirections& beams, const MappingParams& params, double* value,
                            std::uint8_t* observed) {
  const HitCountRuleParams p = params.hit_count;
  std::uint64_t touched = 0;
  traceSweep(g, scan, base_pose, beams, [=, &touched](std::size_t i, bool hit) {
    ++touched;
    observed[i] = 1;  // passed cells keep their value
    if (hit) value[i] = std::min(p.cap, value[i] + p.increment);
  });
  return touched;
}

std::uint64_t logOddsSweep(const GridGeometry& g, const LidarScan& scan, const Pose2& base_pose,
                           const BeamDirections& beams, const MappingParams& params, double* value,
                           std::uint8_t* observed) {
  const LogOddsParams p = params.logodds;
  std::uint64_t touched = 0;
  traceSweep(g, scan, base_pose, beams, [=, &touched](std::size_t i, bool hit) {
    ++touched;
    observed[i] = 1;
    value[i] = hit ? std::min(p.max, value[i] + p.occ) : std::max(p.min, value[i] + p.free);
  });
  return touched;
}

constexpr std::array<MapRuleInfo, 2> kRules{{
    {"hit_count",
     "the reference project's: every hit adds mapping.hit_count.increment to its cell, capped; "
     "no free-space update",
     [](const MappingParams& p) { return p.hit_count.threshold; }, &hitCountSweep},
    {"logodds", "log-odds: hits add mapping.logodds.occ, cells a beam passes add free, clamped",
     [](const MappingParams& p) { return p.logodds.threshold; }, &logOddsSweep},
}};

}  // namespace

std::span<const MapRuleInfo> mapRules() { return kRules; }

const MapRuleInfo* findMapRule(std::string_view name) {
  for (const MapRuleInfo& r : kRules)
    if (r.name == name) return &r;
  return nullptr;
}

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry, const MappingParams& params)
    : geometry_(geometry),
      params_(params),
      rule_(findMapRule(params.rule)),
      value_(geometry.cells(), 0.0),
      observed_(geometry.cells(), 0) {
  if (!rule_) throw std::invalid_argument("unknown mapping rule '" + params.rule + "'");
}

const BeamDirections& BeamDirections::of(const LidarScan& scan) {
  if (scan.ranges_m.size() != cos.size() || scan.angle_min_rad != angle_min_rad ||
      scan.angle_increment_rad != angle_increment_rad) {
    angle_min_rad = scan.angle_min_rad;
    angle_increment_rad = scan.angle_increment_rad;
    cos.resize(scan.ranges_m.size());
    sin.resize(scan.ranges_m.size());
    for (std::size_t k = 0; k < cos.size(); ++k) {
      const double a = angle_min_rad + static_cast<double>(k) * angle_increment_rad;
      cos[k] = std::cos(a);
      sin[k] = std::sin(a);
    }
  }
  return *this;
}

void OccupancyGrid::integrate(const LidarScan& scan, const Pose2& base_pose) {
  const BeamDirections& beams = beams_.of(scan);
  cells_touched_ +=
      rule_->integrate(geometry_, scan, base_pose, beams, params_, value_.data(), observed_.data());
}

CellMap OccupancyGrid::cellMap() const {
  CellMap m;
  m.geometry = geometry_;
  m.cells.resize(value_.size());
  const double t = threshold();  // hoisted: the stores to m.cells could alias params_
  for (std::size_t i = 0; i < value_.size(); ++i)
    m.cells[i] = !observed_[i] ? Cell::Unknown : value_[i] > t ? Cell::Occupied : Cell::Free;
  return m;
}

BinaryGrid OccupancyGrid::obstacles() const {
  BinaryGrid g;
  g.geometry = geometry_;
  g.occupied.resize(value_.size());
  const double t = threshold();
  for (std::size_t i = 0; i < value_.size(); ++i) g.occupied[i] = value_[i] > t ? 1 : 0;
  return g;
}

}  // namespace ab
