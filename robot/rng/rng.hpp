// Deterministic random numbers: seed derivation (splitmix64) and the per-episode generator
// (xoshiro256**), with our own distributions so results do not depend on the standard library.
#pragma once

#include <array>
#include <cstdint>

namespace ab {

// The splitmix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The documented episode seed: seed = m(m(m(S) ^ config) ^ episode), m = splitmix64.
constexpr std::uint64_t deriveEpisodeSeed(std::uint64_t scenario_seed, std::uint64_t config_index,
                                          std::uint64_t episode_index) {
  return splitmix64(splitmix64(splitmix64(scenario_seed) ^ config_index) ^ episode_index);
}

// Independent sub-streams of one episode: each noise source draws from its own stream, so
// switching one source on or off leaves every other source's numbers unchanged.
enum class Stream : std::uint64_t {
  ParamDraws = 1,  // per-episode draws of scenario parameters given as ranges
  StartPose = 2,
  BlockLayout = 3,
  Encoders = 4,
  Compass = 5,
  Lidar = 6,
  Sway = 7,
  Stack = 8,  // the robot's own software (planners, particle filters)
  Camera = 9,
};

// xoshiro256** 1.0 (Blackman, Vigna 2018).
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  Rng(std::uint64_t episode_seed, Stream stream);

  std::uint64_t next();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  double uniform(double lo, double hi);
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);
  // Standard normal by the Marsaglia polar method (uses only +, *, log, sqrt: exact IEEE ops
  // plus glibc's correctly rounded log).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  // A seed for a library's own generator (e.g. OMPL's setLocalSeed), drawn from this stream.
  std::uint32_t seed32() { return static_cast<std::uint32_t>(next() >> 32); }

 private:
  std::array<std::uint64_t, 4> s_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace ab
