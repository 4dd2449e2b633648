// Weighted fusion of block sightings; see block_map.hpp.
#include "robot/perception/block_map.hpp"

#include <algorithm>

namespace ab {

void BlockMap::add(const BlockSighting& s) {
  const double w = 1.0 / std::max(s.range_m * s.range_m, 1e-6);
  MappedBlock* nearest = nullptr;
  double best = fuse_radius_m_;
  for (MappedBlock& b : blocks_) {
    const double d = (b.position_m - s.position_m).norm();
    if (d <= best) {
      best = d;
      nearest = &b;
    }
  }
  if (!nearest) {
    blocks_.push_back({s.position_m, w, 1});
    return;
  }
  nearest->position_m =
      (nearest->weight * nearest->position_m + w * s.position_m) / (nearest->weight + w);
  nearest->weight += w;
  ++nearest->sightings;
}

std::vector<Eigen::Vector3d> BlockMap::positions() const {
  std::vector<Eigen::Vector3d> out;
  for (const MappedBlock& b : blocks_) out.push_back(b.position_m);
  return out;
}

}  // namespace ab
