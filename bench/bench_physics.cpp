// Speed of the simulated robot: one physics step (Box2D + traction + the drive ODE), the drive
// dynamics alone (ARKODE's ERKStep and CVODE), one lidar scan with the static ray caster and with Box2D's RayCast, and
// sim-seconds per wall-second of a loop.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "robot/rng/rng.hpp"
#include "sim/world/drive_ode.hpp"
#include "sim/world/lidar_model.hpp"
#include "sim/world/ray_caster.hpp"
#include "sim/world/sim_world.hpp"
#include "sim/world/static_geometry.hpp"
#include "tests/support/store_fixture.hpp"

namespace {

using namespace ab;

// Poses along the store's aisles, where a scan sees shelves on both sides.
std::vector<Pose2> aislePoses() {
  std::vector<Pose2> poses;
  const double aisle_y[4] = {-5.6, -1.97, 1.97, 5.6};
  for (int i = 0; i < 16; ++i) poses.push_back({-3.0 + 0.9 * i, aisle_y[i % 4], 0.4 * i});
  return poses;
}

// A controller-like command: changes every control step (2 physics steps).
WheelCommand wavyCommand(long step) {
  const double k = 0.2 * std::sin(0.05 * static_cast<double>(step / 2));
  return {4.0 + k, 4.0 - k};
}

Scenario benchScenario() {
  Scenario s = referenceStoreScenario();
  s.robot.start = {-8.0, -2.0, 0.0};
  return s;
}

void BM_PhysicsStep(benchmark::State& state) {
  const Scenario s = benchScenario();
  SimWorld sim(s, fixtureSetup(s, 1));
  long i = 0;
  for (auto _ : state) {
    if (i % 2 == 0) sim.command(wavyCommand(i));
    sim.step();
    if (++i % 2000 == 0) sim.placeRobot(s.robot.start);  // stay inside the store
  }
  benchmark::DoNotOptimize(sim.truth());
}
BENCHMARK(BM_PhysicsStep);

void BM_PhysicsStepConstantCommand(benchmark::State& state) {
  const Scenario s = benchScenario();
  SimWorld sim(s, fixtureSetup(s, 1));
  sim.command({4.0, 4.0});
  long i = 0;
  for (auto _ : state) {
    sim.step();
    if (++i % 1500 == 0) sim.placeRobot(s.robot.start);
  }
  benchmark::DoNotOptimize(sim.truth());
}
BENCHMARK(BM_PhysicsStepConstantCommand);

// DriveOde alone on episode-like inputs: the wavy command (a restart every control step), the
// torso forcing redrawn every 0.1 s (another restart), a base acceleration that moves every
// step. The counters are the integrator's work per physics step (DriveOdeStats). Argument 0:
// CVODE Adams, 1: ARKODE ERKStep, third order (the simulator's default), each at the tolerance
// it needs for the documented error bounds.
void BM_DriveOdeStep(benchmark::State& state) {
  const RobotParams robot = benchScenario().robot;
  const DriveOdeSettings settings = driveOdeSettings(
      state.range(0) == 1 ? DriveIntegrator::ArkodeErk3 : DriveIntegrator::CvodeAdams);
  DriveOde ode(robot, settings);
  Rng rng(7);
  DriveInputs in;
  long i = 0, next_forcing = 0;
  for (auto _ : state) {
    const double t0_s = 0.016 * static_cast<double>(i);
    bool jump = false;
    if (i % 2 == 0) {
      const WheelCommand c = wavyCommand(i);
      in.cmd_left_rad_s = c.left_rad_s;
      in.cmd_right_rad_s = c.right_rad_s;
      jump = true;
    }
    if (t0_s / robot.sway.forcing_interval_s + 1e-9 >= static_cast<double>(next_forcing)) {
      ++next_forcing;
      in.force_x_n = robot.sway.forcing_std_n * rng.normal();
      in.force_y_n = robot.sway.forcing_std_n * rng.normal();
      jump = true;
    }
    in.base_accel_x_m_s2 = 0.2 * std::sin(0.5 * t0_s);
    in.base_accel_y_m_s2 = 0.1 * std::cos(0.9 * t0_s);
    ode.setInputs(in, jump);
    ode.advance(t0_s + 0.016);
    ++i;
  }
  const DriveOdeStats st = ode.stats();
  const auto per_step = [&](long v) {
    return benchmark::Counter(static_cast<double>(v), benchmark::Counter::kAvgIterations);
  };
  state.counters["steps"] = per_step(st.steps);
  state.counters["rhs"] = per_step(st.rhs_evals);
  state.counters["err_fails"] = per_step(st.error_test_fails);
  state.counters["nl_iters"] = per_step(st.nonlin_iters);
  state.counters["reinits"] = per_step(st.reinits);
}
BENCHMARK(BM_DriveOdeStep)->Arg(0)->Arg(1);

// One full sweep as the SimWorld takes it: fan set-up, ray casting, limits, and range noise
// when the argument is 1.
void BM_LidarSweepCaster(benchmark::State& state) {
  const Scenario s = benchScenario();
  b2World world(b2Vec2(0.0f, 0.0f));
  addStaticGeometry(world, s.world);
  StaticRayCaster caster(world);
  LidarModel lidar(s.robot.lidar, state.range(0) != 0, 1);
  const std::vector<Pose2> poses = aislePoses();
  std::size_t k = 0;
  for (auto _ : state) {
    const LidarScan& scan = lidar.sweep(0.0, poses[k++ % poses.size()], caster);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
}
BENCHMARK(BM_LidarSweepCaster)->Arg(0)->Arg(1);

// The same 667 rays through b2World::RayCast, one call per ray.
void BM_LidarScanBox2D(benchmark::State& state) {
  const Scenario s = benchScenario();
  b2World world(b2Vec2(0.0f, 0.0f));
  addStaticGeometry(world, s.world);
  const LidarParams& p = s.robot.lidar;
  const std::vector<Pose2> poses = aislePoses();
  std::vector<float> fractions(p.rays);
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose2 sensor = poses[k++ % poses.size()].compose({p.mount_x_m, p.mount_y_m, 0.0});
    const b2Vec2 origin(static_cast<float>(sensor.x_m), static_cast<float>(sensor.y_m));
    for (int i = 0; i < p.rays; ++i) {
      const double a = sensor.yaw_rad - p.fov_rad / 2 + i * p.fov_rad / (p.rays - 1);
      const b2Vec2 end(static_cast<float>(origin.x + p.range_max_m * std::cos(a)),
                       static_cast<float>(origin.y + p.range_max_m * std::sin(a)));
      fractions[i] = box2dRayCast(world, origin, end);
    }
    benchmark::DoNotOptimize(fractions.data());
  }
}
BENCHMARK(BM_LidarScanBox2D);

// Sim-seconds per wall-second of a base-only episode loop: physics steps, a controller-like
// command every control step, encoders read every control step, the lidar read at its 10 Hz.
void realTimeFactor(bool lidar_on) {
  Scenario s = benchScenario();
  s.robot.lidar.enabled = lidar_on;
  SimWorld sim(s, fixtureSetup(s, 1));
  const long steps = 200000;  // 3200 s of simulated time
  long scans = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    if (i % 2 == 0) {
      sim.command(wavyCommand(i));
      benchmark::DoNotOptimize(sim.encoders());
    }
    if (sim.lidar() != nullptr) ++scans;
    sim.step();
    if (i % 2000 == 1999) sim.placeRobot(s.robot.start);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double sim_s = sim.time_s();
  std::printf(
      "episode loop, lidar %s: %.0f sim-s in %.3f wall-s = %.0f x real time (%ld scans, %.2f us "
      "per step)\n",
      lidar_on ? "10 Hz" : "off  ", sim_s, wall_s, sim_s / wall_s, scans, 1e6 * wall_s / steps);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  realTimeFactor(false);
  realTimeFactor(true);
  return 0;
}
