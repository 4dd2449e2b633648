// Named random streams for the robot's software: a component asks for its stream by name and
// gets numbers that depend only on the episode's seed and that name, whatever else draws and in
// whatever order the parts are made (Drake's rule: randomness only through explicit inputs).
#pragma once

#include <cstdint>
#include <string_view>

#include "robot/rng/rng.hpp"

namespace ab {

// FNV-1a, 64 bit: a fixed hash of text (stream names, digests, journal checksums).
constexpr std::uint64_t fnv1a64(std::string_view bytes,
                                std::uint64_t hash = 0xcbf29ce484222325ull) {
  for (const char ch : bytes) {
    hash ^= static_cast<unsigned char>(ch);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

class RandomStreams {
 public:
  explicit RandomStreams(std::uint64_t episode_seed) : episode_seed_(episode_seed) {}

  // The seed of the stream called `name`. The built-in stack's streams ("ik",
  // "particle_filter", "planner", "explorer", "plan_queries") keep the seeds they had when they
  // were drawn in that order from the episode's Stack stream, so results stay byte-identical;
  // any other name is hashed with the episode's seed.
  std::uint64_t seed(std::string_view name) const;
  // A generator on that stream.
  Rng stream(std::string_view name) const { return Rng(seed(name)); }
  std::uint64_t episodeSeed() const { return episode_seed_; }

 private:
  std::uint64_t episode_seed_;
};

}  // namespace ab
