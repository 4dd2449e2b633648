// The occupancy grid the robot builds from lidar sweeps and its pose belief, with one of the
// update rules of the table mapRules() (mapping.rule): the reference project's hit counting or
// log-odds with ray-traced free space.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "robot/api/readings.hpp"
#include "robot/geom/grid_map.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/mapping/cell_map.hpp"
#include "robot/mapping/mapping_params.hpp"

namespace ab {

// Each beam's direction in the sensor frame (cos and sin of angle_min + k * increment), kept
// while the sweeps have the same beams.
struct BeamDirections {
  double angle_min_rad = 0.0, angle_increment_rad = 0.0;
  std::vector<double> cos, sin;
  const BeamDirections& of(const LidarScan& scan);  // remade when the beams differ
};

// One update rule (mapping.rule): its scenario spelling, what it does in one line, its obstacle
// threshold and its sweep update (one loop per rule, so the per-cell update tests no rule).
struct MapRuleInfo {
  std::string_view name;
  std::string_view meaning;
  double (*threshold)(const MappingParams& params);  // a cell above it is an obstacle
  // Adds the sweep taken at `base_pose` to the cells (one value and one observed flag each);
  // returns the cells updated.
  std::uint64_t (*integrate)(const GridGeometry& geometry, const LidarScan& scan,
                             const Pose2& base_pose, const BeamDirections& beams,
                             const MappingParams& params, double* value, std::uint8_t* observed);
};

// The rules in the order the key reference lists them; the rule `name`, nullptr when none.
std::span<const MapRuleInfo> mapRules();
const MapRuleInfo* findMapRule(std::string_view name);

class OccupancyGrid {
 public:
  // Throws std::invalid_argument when params.rule is not a rule of mapRules().
  OccupancyGrid(const GridGeometry& geometry, const MappingParams& params);

  // Adds one sweep taken at `base_pose` (the believed pose of the base in the grid's frame).
  // Beam i leaves the sensor origin (base_pose ∘ mount) at angle_min + i * increment. A range in
  // [range_min, range_max] is a hit: the cells the beam crosses (exact traversal,
  // ray_traversal.hpp) are passed, the end cell is hit. A +inf range (or above range_max) is a
  // max-range beam: the cells up to range_max are passed and nothing is hit. Ranges below
  // range_min or NaN are ignored. Seed rule: hit cells += increment (cap), passed cells keep
  // their value. Log-odds: hit += occ, passed += free, clamped to [min, max]. Both rules mark
  // every passed and hit cell as observed.
  void integrate(const LidarScan& scan, const Pose2& base_pose);

  const GridGeometry& geometry() const { return geometry_; }
  // The rule's value: hit level (seed) or log-odds.
  double value(int ix, int iy) const { return value_[geometry_.index(ix, iy)]; }
  bool observed(int ix, int iy) const { return observed_[geometry_.index(ix, iy)] != 0; }
  // Value above the rule's threshold (seed: > threshold; log-odds: > logodds.threshold).
  bool occupied(int ix, int iy) const { return isOccupied(geometry_.index(ix, iy)); }

  // Unknown = never observed; Occupied = above threshold; Free = observed, not occupied.
  CellMap cellMap() const;
  // The occupied cells (unknown counts as free), for scoring and likelihood fields.
  BinaryGrid obstacles() const;
  const std::vector<std::uint8_t>& observedMask() const { return observed_; }
  // Cells updated so far, one per beam that passes or ends in a cell (the work of integrate(),
  // for the speed benchmark's cost floor).
  std::uint64_t cellsTouched() const { return cells_touched_; }

 private:
  bool isOccupied(std::size_t i) const { return value_[i] > threshold(); }
  double threshold() const { return rule_->threshold(params_); }

  GridGeometry geometry_;
  MappingParams params_;
  const MapRuleInfo* rule_;
  std::vector<double> value_;
  std::vector<std::uint8_t> observed_;
  std::uint64_t cells_touched_ = 0;
  BeamDirections beams_;
};

}  // namespace ab
