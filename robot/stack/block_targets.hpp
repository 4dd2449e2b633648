// The autonomous mission's ledger of mapped blocks: which are worth a trip (seen often enough,
// on a shelf of the store plan, not a second estimate of a block already dealt with), how often
// each was tried, and which are collected or given up.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/api/mission_params.hpp"
#include "robot/perception/block_map.hpp"

namespace ab {

enum class TargetStatus { Open, Collected, GivenUp };

class BlockTargets {
 public:
  explicit BlockTargets(const AutonomyParams& params) : params_(params) {}

  // Entries of `map` (indices are stable: the map only appends) that are open, have at least
  // min_sightings, and lie farther than duplicate_radius_m from every closed entry.
  std::vector<int> candidates(const BlockMap& map) const;

  TargetStatus status(int i) const;
  int attempts(int i) const;
  void markCollected(int i, const BlockMap& map);
  // One failed attempt; the entry is given up after attempts_per_block of them.
  void markFailed(int i, const BlockMap& map);
  // Given up at once (no pre-grasp pose, no path).
  void giveUp(int i, const BlockMap& map);
  int collected() const;

  // Two estimates closer than this are one block (3D: the two boards of a unit are 0.5 m apart).
  static constexpr double duplicate_radius_m = 0.12;

 private:
  struct Entry {
    TargetStatus status = TargetStatus::Open;
    int attempts = 0;
    Eigen::Vector3d closed_at_m = Eigen::Vector3d::Zero();
  };
  Entry& entry(int i);
  void close(int i, TargetStatus s, const BlockMap& map);

  AutonomyParams params_;
  std::vector<Entry> entries_;
};

}  // namespace ab
