// drawEpisodeSetup: one episode's parameter draws, start jitter and block layout, each from its
// own stream of the episode seed so that switching one on leaves the others' numbers unchanged.
#include <algorithm>
#include <stdexcept>

#include "robot/api/input_error.hpp"
#include "sim/scenario/fields.hpp"
#include "sim/scenario/shelf_slots.hpp"
#include "sim/scenario/validate.hpp"

namespace ab {

EpisodeSetup drawEpisodeSetup(const Scenario& scenario, std::uint64_t episode_seed) {
  EpisodeSetup setup;
  setup.seed = episode_seed;
  setup.robot = scenario.robot;
  setup.blocks = scenario.world.blocks;
  const Randomization& rz = scenario.randomize;

  if (!rz.params.empty()) {
    // The robot table says where each drawn key lives; draws run in file order.
    const Table table = robotFields(setup.robot);
    Rng rng(episode_seed, Stream::ParamDraws);
    for (const ParamDraw& d : rz.params) {
      const Field* f = findField(table, d.key);
      if (f && f->real) {
        *f->real = rng.uniform(d.lo, d.hi);
      } else if (f && f->integer) {
        const auto lo = static_cast<std::int64_t>(d.lo), hi = static_cast<std::int64_t>(d.hi);
        *f->integer = static_cast<int>(lo + static_cast<std::int64_t>(rng.below(hi - lo + 1)));
      } else {
        throw std::invalid_argument("drawEpisodeSetup: '" + d.key +
                                    "' is not a drawable robot key");
      }
    }
    // Draws are checked one by one at load time; keys that constrain each other (lidar ranges,
    // mask indices) can only be checked once drawn. Such an episode ends as an error row.
    if (const auto p = robotProblem(setup.robot)) {
      throw InputError("randomize", 0, p->key, p->message + " (after this episode's draws)");
    }
  }

  if (rz.start_xy_m > 0.0 || rz.start_yaw_rad > 0.0) {
    Rng rng(episode_seed, Stream::StartPose);
    Pose2& start = setup.robot.start;
    const double dx = rng.uniform(-rz.start_xy_m, rz.start_xy_m);
    const double dy = rng.uniform(-rz.start_xy_m, rz.start_xy_m);
    const double dyaw = rng.uniform(-rz.start_yaw_rad, rz.start_yaw_rad);
    start.x_m += dx;
    start.y_m += dy;
    if (rz.start_yaw_rad > 0.0) start.yaw_rad = wrapAngle(start.yaw_rad + dyaw);
  }

  if (rz.blocks) {
    const double size_m = layoutBlockSize(scenario.world);
    std::vector<Vec3> slots = shelfSlots(scenario.world, size_m);
    const std::size_t k = std::min<std::size_t>(rz.block_count, slots.size());
    // Partial Fisher-Yates: the first k slots become a uniform random k-subset, in draw order.
    Rng rng(episode_seed, Stream::BlockLayout);
    setup.blocks.clear();
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t j = i + static_cast<std::size_t>(rng.below(slots.size() - i));
      std::swap(slots[i], slots[j]);
      setup.blocks.push_back(Block{slots[i], size_m});
    }
  }
  return setup;
}

}  // namespace ab
