// The ledger of mapped blocks; see block_targets.hpp.
#include "robot/stack/block_targets.hpp"

namespace ab {

BlockTargets::Entry& BlockTargets::entry(int i) {
  if (static_cast<std::size_t>(i) >= entries_.size())
    entries_.resize(static_cast<std::size_t>(i) + 1);
  return entries_[static_cast<std::size_t>(i)];
}

TargetStatus BlockTargets::status(int i) const {
  return static_cast<std::size_t>(i) < entries_.size()
             ? entries_[static_cast<std::size_t>(i)].status
             : TargetStatus::Open;
}

int BlockTargets::attempts(int i) const {
  return static_cast<std::size_t>(i) < entries_.size()
             ? entries_[static_cast<std::size_t>(i)].attempts
             : 0;
}

std::vector<int> BlockTargets::candidates(const BlockMap& map) const {
  std::vector<int> out;
  const std::vector<MappedBlock>& blocks = map.blocks();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const int k = static_cast<int>(i);
    if (status(k) != TargetStatus::Open || blocks[i].sightings < params_.min_sightings) continue;
    bool duplicate = false;
    for (const Entry& e : entries_)
      if (e.status != TargetStatus::Open &&
          (e.closed_at_m - blocks[i].position_m).norm() < duplicate_radius_m)
        duplicate = true;
    if (!duplicate) out.push_back(k);
  }
  return out;
}

void BlockTargets::close(int i, TargetStatus s, const BlockMap& map) {
  Entry& e = entry(i);
  e.status = s;
  e.closed_at_m = map.blocks()[static_cast<std::size_t>(i)].position_m;
}

void BlockTargets::markCollected(int i, const BlockMap& map) {
  ++entry(i).attempts;
  close(i, TargetStatus::Collected, map);
}

void BlockTargets::markFailed(int i, const BlockMap& map) {
  if (++entry(i).attempts >= params_.attempts_per_block) close(i, TargetStatus::GivenUp, map);
}

void BlockTargets::giveUp(int i, const BlockMap& map) { close(i, TargetStatus::GivenUp, map); }

int BlockTargets::collected() const {
  int n = 0;
  for (const Entry& e : entries_) n += e.status == TargetStatus::Collected;
  return n;
}

}  // namespace ab
