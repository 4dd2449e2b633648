// The named streams' seeds; see random_streams.hpp.
#include "robot/rng/random_streams.hpp"

#include <array>

namespace ab {
namespace {

// The built-in stack's streams in the order their seeds were once drawn from the Stack stream.
constexpr std::array<std::string_view, 5> kBuiltinOrder = {"ik", "particle_filter", "planner",
                                                           "explorer", "plan_queries"};

}  // namespace

std::uint64_t RandomStreams::seed(std::string_view name) const {
  Rng rng(episode_seed_, Stream::Stack);
  std::uint64_t s = rng.next();
  for (const std::string_view builtin : kBuiltinOrder) {
    if (builtin == name) return s;
    s = rng.next();
  }
  return splitmix64(s ^ fnv1a64(name));
}

}  // namespace ab
