// Speed of the arm's kinematics: forward kinematics with the grasp Jacobian, and the IK solves a
// grasp plan makes (position, horizontal approach and finger axis: 9 task rows), both for
// shelf targets the arm reaches and for ones it cannot (every restart runs to its limit).
#include <benchmark/benchmark.h>

#include <vector>

#include "robot/arm/arm_ik.hpp"

namespace {

using namespace ab;

JointVector armOut() {
  JointVector q;
  q << 0.15, 1.3, -0.2, 0, -0.2, 0, 0, 0;  // the arm_out preset, torso part-way up
  return q;
}

// Grasp targets in base_link as the grasp machine asks for them: a block on a shelf board ahead
// of the robot, approached horizontally along +x with the fingers closing horizontally.
IkTarget shelfTarget(double x_m, double y_m, double z_m) {
  const Eigen::Vector3d a = Eigen::Vector3d::UnitX();
  return {Eigen::Vector3d(x_m, y_m, z_m), a, Eigen::Vector3d::UnitZ().cross(a)};
}

std::vector<IkTarget> reachableTargets() {
  std::vector<IkTarget> t;
  for (const double z : {0.55, 0.75, 0.95})
    for (const double y : {-0.15, 0.0, 0.15}) t.push_back(shelfTarget(0.65, y, z));
  return t;
}

void BM_ForwardKinematicsAndJacobian(benchmark::State& state) {
  const ArmModel m = tiagoSteelArm();
  JointVector q = armOut();
  for (auto _ : state) {
    q[3] += 1e-6;
    const ArmFrames f = forwardKinematics(m, q);
    benchmark::DoNotOptimize(graspJacobian(m, f));
  }
}
BENCHMARK(BM_ForwardKinematicsAndJacobian);

void BM_IkShelfTargetReached(benchmark::State& state) {
  const ArmModel m = tiagoSteelArm();
  const std::vector<IkTarget> targets = reachableTargets();
  std::size_t i = 0;
  long iterations = 0, reached = 0, solves = 0;
  for (auto _ : state) {
    const IkResult r = solveIk(m, targets[i % targets.size()], armOut(), 1000 + i);
    ++i;
    iterations += r.iterations;
    reached += r.reachable;
    ++solves;
  }
  state.counters["iterations_per_solve"] = double(iterations) / double(solves);
  state.counters["reached_%"] = 100.0 * double(reached) / double(solves);
}
BENCHMARK(BM_IkShelfTargetReached);

void BM_IkShelfTargetTooFar(benchmark::State& state) {
  const ArmModel m = tiagoSteelArm();
  const IkTarget t = shelfTarget(1.4, 0.0, 0.8);  // beyond the arm's span: all restarts run out
  std::uint64_t seed = 1;
  long iterations = 0, solves = 0;
  for (auto _ : state) {
    const IkResult r = solveIk(m, t, armOut(), seed++);
    iterations += r.iterations;
    ++solves;
  }
  state.counters["iterations_per_solve"] = double(iterations) / double(solves);
}
BENCHMARK(BM_IkShelfTargetTooFar);

}  // namespace

BENCHMARK_MAIN();
