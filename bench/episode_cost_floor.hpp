// The cost floor of one episode, for bench_episode: the episode's physics steps, lidar rays,
// map cells updated and camera pixels, each at its primitive's own CPU cost measured in the same
// run. An instrumented copy of the episode's control loop (program step, commands, physics
// substeps; sim/episode/episode.cpp) times the physics step and the two sensor reads where they
// happen; the map's cells are priced by re-adding sweeps of the same episode to a fresh grid.
// What the episode costs beyond the floor is everything else: planning, exploration, IK,
// detection, control, scoring. CPU time of the calling thread throughout (the machine may be
// shared).
#pragma once

#include <time.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "robot/api/robot_program.hpp"
#include "robot/arm/arm_model.hpp"
#include "robot/mapping/occupancy_grid.hpp"
#include "robot/rng/random_streams.hpp"
#include "robot/rng/rng.hpp"
#include "robot/stack/builtin_program.hpp"
#include "robot/stack/robot_stack.hpp"
#include "sim/episode/episode_world.hpp"
#include "sim/episode/robot_knowledge_builder.hpp"
#include "sim/episode/worker_resources.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab::bench {

inline double threadCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// What one timed interval adds by reading the clock twice (a system call in a VM, ~0.1-1 us):
// subtracted from every interval timed in place, so the floor holds the primitives alone.
inline double clockOverhead_s() {
  constexpr int kReads = 20000;
  const double t0 = threadCpu_s();
  for (int i = 0; i < kReads; ++i) threadCpu_s();
  return (threadCpu_s() - t0) / kReads;
}

struct EpisodeCosts {
  double sim_s = 0.0;
  int blocks_in_basket = 0;
  long physics_steps = 0;
  double physics_s = 0.0;
  long sweeps = 0, rays = 0;
  double lidar_s = 0.0;
  long frames = 0, pixels = 0;
  double camera_s = 0.0;
  std::uint64_t map_cells = 0;
  double map_cell_s = 0.0;  // one cell update, measured on this episode's sweeps
  double floor_s() const {
    return physics_s + lidar_s + camera_s + static_cast<double>(map_cells) * map_cell_s;
  }
};

// The episode's own world behind the robot's sensor port, timing the reads that compute a
// sweep or render a frame, and keeping a few sweeps (with the true pose) to price the map.
class TimedPort final : public SensorPort {
 public:
  TimedPort(EpisodeWorld& world, EpisodeCosts& costs, double overhead_s)
      : world_(world), costs_(costs), overhead_s_(overhead_s) {}
  void enable(Sensor sensor, double period_s) override { world_.enable(sensor, period_s); }
  void limitLidarRange(double range_m) override { world_.limitLidarRange(range_m); }
  double time_s() const override { return world_.time_s(); }
  EncoderReading encoders() override { return world_.encoders(); }
  CompassReading compass() override { return world_.compass(); }
  const LidarScan* lidar() override {
    const double t0 = threadCpu_s();
    const LidarScan* scan = world_.lidar();
    if (!scan) return nullptr;
    costs_.lidar_s += threadCpu_s() - t0 - overhead_s_;
    ++costs_.sweeps;
    costs_.rays += static_cast<long>(scan->ranges_m.size());
    if (costs_.sweeps % 16 == 1 && kept.size() < 64)
      kept.push_back({*scan, world_.base().truth().pose});
    return scan;
  }
  const CameraImage* camera() override {
    const double t0 = threadCpu_s();
    const CameraImage* frame = world_.camera();
    if (!frame) return nullptr;
    costs_.camera_s += threadCpu_s() - t0 - overhead_s_;
    ++costs_.frames;
    costs_.pixels += static_cast<long>(frame->width_px) * frame->height_px;
    return frame;
  }
  ArmReading arm() override { return world_.arm(); }

  struct KeptSweep {
    LidarScan scan;
    Pose2 pose;
  };
  std::vector<KeptSweep> kept;

 private:
  EpisodeWorld& world_;
  EpisodeCosts& costs_;
  double overhead_s_;
};

// Seconds per cell update of OccupancyGrid::integrate on `sweeps`, added repeatedly to a fresh
// grid of `geometry` (at least ~50 ms of work, so the clock's resolution does not matter).
inline double mapCellCost_s(const std::vector<TimedPort::KeptSweep>& sweeps,
                            const GridGeometry& geometry, const MappingParams& params) {
  if (sweeps.empty()) return 0.0;
  OccupancyGrid grid(geometry, params);
  const double t0 = threadCpu_s();
  double elapsed = 0.0;
  while (elapsed < 0.05) {
    for (const TimedPort::KeptSweep& k : sweeps) grid.integrate(k.scan, k.pose);
    elapsed = threadCpu_s() - t0;
  }
  return grid.cellsTouched() > 0 ? elapsed / static_cast<double>(grid.cellsTouched()) : 0.0;
}

// Episode `episode` of config 0, run once through the instrumented loop (a single run: every
// mission but UMBmark's squares). sim_s and blocks_in_basket let the caller check that it is
// the episode runEpisode runs.
inline EpisodeCosts measureEpisodeCosts(const Scenario& scenario, int episode,
                                        WorkerResources& resources) {
  EpisodeCosts c;
  const std::uint64_t seed =
      deriveEpisodeSeed(scenario.seed, 0, static_cast<std::uint64_t>(episode));
  const EpisodeSetup setup = drawEpisodeSetup(scenario, seed);
  const ArmModel arm = tiagoSteelArm();
  CameraRenderer* renderer =
      setup.robot.camera.enabled
          ? &resources.renderer(setup.robot.camera.width_px, setup.robot.camera.height_px)
          : nullptr;
  const Components& components = *scenario.components;
  const ArmHold hold = makeMission(scenario.mission, components)->protocol().hold;
  EpisodeWorld world(scenario, setup, arm, armHoldCommand(scenario.arm, hold), renderer);
  const RobotKnowledge knowledge = robotKnowledge(scenario);
  const auto settings = std::make_shared<const StackSettings>(stackSettings(scenario));
  const ComponentParams params = programParams(scenario, settings);
  const RandomStreams random(setup.seed);
  const std::unique_ptr<RobotProgram> program =
      components.programs.make("robot program", scenario.program.name,
                               {knowledge, params, components, random, false, {}, {}});
  const double overhead_s = clockOverhead_s();
  TimedPort port(world, c, overhead_s);
  CommandSink sink;
  const int substeps =
      static_cast<int>(std::lround(scenario.sim.control_step_s / scenario.sim.physics_step_s));
  program->begin(port, RunStart{});
  while (world.time_s() < scenario.sim.max_time_s - 1e-9) {
    sink.events().clear();
    program->step(port, sink);
    const RobotCommand cmd = sink.take();
    if (program->finished()) break;
    world.command(cmd);
    const double t0 = threadCpu_s();
    for (int k = 0; k < substeps; ++k) world.step();
    c.physics_s += threadCpu_s() - t0 - overhead_s;
    c.physics_steps += substeps;
  }
  c.sim_s = world.time_s();
  c.blocks_in_basket = world.armTruth().blocksInBasket();
  if (const auto* builtin = dynamic_cast<const BuiltinStackProgram*>(program.get()))
    if (const OccupancyGrid* map = builtin->stack().model().map()) {
      c.map_cells = map->cellsTouched();
      c.map_cell_s = mapCellCost_s(port.kept, map->geometry(), settings->mapping);
    }
  return c;
}

}  // namespace ab::bench
