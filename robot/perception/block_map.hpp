// The robot's map of target blocks: repeated sightings of the same block (closer than the fuse
// radius to a mapped block) are averaged, nearer sightings weighted more, since a pixel's error
// grows with range.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/perception/block_localizer.hpp"

namespace ab {

struct MappedBlock {
  Eigen::Vector3d position_m;
  double weight = 0.0;  // sum of sighting weights
  int sightings = 0;
};

class BlockMap {
 public:
  explicit BlockMap(double fuse_radius_m) : fuse_radius_m_(fuse_radius_m) {}

  // Fuses into the nearest entry within the fuse radius, else starts a new one. Weight 1/range²:
  // the position error of a back-projected pixel grows about linearly with range.
  void add(const BlockSighting& s);

  const std::vector<MappedBlock>& blocks() const { return blocks_; }
  std::vector<Eigen::Vector3d> positions() const;

 private:
  double fuse_radius_m_;
  std::vector<MappedBlock> blocks_;
};

}  // namespace ab
