// The grasp state machine driving the simulated arm: the reference project's state sequence for one
// grasp with its timing (preset strategy), and a full IK grasp from a shelf with a pre-grasp
// approach.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "robot/arm/grasp_machine.hpp"
#include "sim/world/arm_sim.hpp"

namespace ab {
namespace {

constexpr double kDt = 0.032;

JointVector preset(const ArmPreset& p, double torso_m = 0.35) {
  JointVector q;
  q[0] = torso_m;
  for (int i = 0; i < 7; ++i) q[i + 1] = p[i];
  return q;
}

// Runs the machine against the sim with the base standing still until it is idle again;
// returns the time it became idle.
double runGrasp(GraspMachine& m, ArmSim& sim, const GraspRequest& req, const Pose2& base) {
  m.begin(req, 0.0);
  double t = 0.0;
  for (int k = 0; k < 5000 && (k == 0 || !m.idle()); ++k) {
    t = k * kDt;
    const ArmCommand cmd = m.step({t, 12.5, -3.0}, sim.reading());
    sim.command(cmd, t);
    sim.step(t, kDt, base);
  }
  return t;
}

std::vector<std::string> names(const GraspMachine& m) {
  std::vector<std::string> out;
  for (const GraspEvent& e : m.events()) out.push_back(e.state);
  return out;
}

double eventTime(const GraspMachine& m, const std::string& state) {
  for (const GraspEvent& e : m.events())
    if (e.state == state) return e.t_s;
  return -1.0;
}

// A move commanded at t0 is seen as done at the first control step at or after t0 + T.
void expectMoveTime(double t0, double t1, double duration_s) {
  EXPECT_GE(t1, t0 + duration_s - 1e-9);
  EXPECT_LT(t1, t0 + duration_s + kDt + 1e-9);
}

TEST(ArmGrasp, PresetSequenceAndTiming) {
  const ArmModel model = tiagoSteelArm();
  ArmParams params;
  ArmPhysicsParams physics;
  World world;
  const Pose2 base{0.0, 0.0, 0.0};
  const Eigen::Vector3d c = baseInWorld(model, base) *
                            forwardKinematics(model, preset(params.grab_high)).grasp.translation();
  world.blocks.push_back({{c.x(), c.y(), c.z()}, 0.07});
  const ArmCommand hold{toJointArray(preset(params.basket)), params.finger_open_m, {}, 0.0};
  ArmSim sim(model, physics, world, preset(params.basket), params.finger_open_m);
  GraspMachine m(model, params, hold, 1);
  GraspRequest req;
  req.level = ShelfLevel::High;
  const double end = runGrasp(m, sim, req, base);

  EXPECT_EQ(names(m), (std::vector<std::string>{"stop", "arm_out", "arm_up", "grab",
                                                "arm_to_basket", "drop", "move"}));
  // Stop needs two encoder readings to see zero speed: arm_out follows one step later.
  EXPECT_DOUBLE_EQ(eventTime(m, "arm_out"), kDt);
  const JointVector v = model.velocity(), a = accelerationLimits(model, physics.accel_time_s);
  const double t_out =
      ArmTrajectory(preset(params.basket), preset(params.arm_out), v, a).duration_s();
  const double t_up =
      ArmTrajectory(preset(params.arm_out), preset(params.grab_high), v, a).duration_s();
  const double t_back =
      ArmTrajectory(preset(params.grab_high), preset(params.basket), v, a).duration_s();
  expectMoveTime(eventTime(m, "arm_out"), eventTime(m, "arm_up"), t_out);
  expectMoveTime(eventTime(m, "arm_up"), eventTime(m, "grab"), t_up);
  // The fingers close 0.045 → 0.0348 m at 0.05 m/s before they stall on the block.
  expectMoveTime(eventTime(m, "grab"), eventTime(m, "arm_to_basket"), 0.0102 / 0.05);
  expectMoveTime(eventTime(m, "arm_to_basket"), eventTime(m, "drop"), t_back);
  expectMoveTime(eventTime(m, "drop"), eventTime(m, "move"), 0.0102 / 0.05);
  EXPECT_EQ(m.attempts(), 1);
  EXPECT_EQ(m.believedGrasps(), 1);
  EXPECT_EQ(sim.blocksInBasket(), 1);
  std::printf("preset grasp cycle: %.3f s simulated (arm_out %.3f, up %.3f, back %.3f)\n", end,
              t_out, t_up, t_back);
}

TEST(ArmGrasp, StopWaitsForTheWheels) {
  const ArmModel model = tiagoSteelArm();
  ArmParams params;
  ArmPhysicsParams physics;
  const ArmCommand hold{toJointArray(preset(params.basket)), params.finger_open_m, {}, 0.0};
  GraspMachine m(model, params, hold, 1);
  m.begin({}, 0.0);
  ArmReading r;
  r.joints = hold.joints;
  // The right wheel still turns: no arm motion yet.
  for (int k = 0; k < 10; ++k) m.step({k * kDt, 1.0, 0.1 * k}, r);
  EXPECT_EQ(m.state(), GraspState::Stop);
  m.step({10 * kDt, 1.0, 0.9}, r);
  EXPECT_EQ(m.state(), GraspState::ArmOut);
}

// A shelf on the robot's left (+y), open towards the robot, boards at 0.54 and 1.04 m; the
// robot faces +x with its centre 0.45 m from the shelf front, like a stop in an aisle.
struct ShelfScene {
  ArmModel model = tiagoSteelArm();
  ArmParams params;
  ArmPhysicsParams physics;
  World world;
  Pose2 base{0.0, 0.0, 0.0};
  explicit ShelfScene(double block_z_m) {
    ShelfUnit u;
    u.center_m = {0.0, 0.70};
    u.size_m = {4.0, 0.5};
    u.front_yaw_rad = -std::numbers::pi / 2;
    u.height_m = 1.5;
    u.board_heights_m = {0.54, 1.04};
    world.shelves.push_back(u);
    world.blocks.push_back({{0.50, 0.575, block_z_m}, 0.07});
    params.strategy = "ik";
  }
  GraspRequest request() const {
    GraspRequest r;
    const auto& c = world.blocks[0].center_m;
    r.block_base_m = Eigen::Vector3d(c[0], c[1], c[2] - model.base_height_m);
    r.approach_base = Eigen::Vector3d::UnitY();
    return r;
  }
};

TEST(ArmGrasp, IkGraspsFromBothBoards) {
  for (double z : {1.075, 0.575}) {
    ShelfScene s(z);
    const ArmCommand hold{toJointArray(preset(s.params.basket)), s.params.finger_open_m, {}, 0.0};
    ArmSim sim(s.model, s.physics, s.world, preset(s.params.basket), s.params.finger_open_m);
    GraspMachine m(s.model, s.params, hold, 99);
    const double end = runGrasp(m, sim, s.request(), s.base);
    EXPECT_EQ(names(m),
              (std::vector<std::string>{"stop", "arm_out", "pre_grasp", "approach", "grab",
                                        "retreat", "arm_to_basket", "drop", "move"}))
        << "block z " << z;
    ASSERT_FALSE(sim.graspOutcomes().empty());
    EXPECT_TRUE(sim.graspOutcomes()[0].success)
        << "z " << z << ": " << sim.graspOutcomes()[0].reason << " " << sim.lastCollisionLink();
    EXPECT_EQ(sim.blocksInBasket(), 1) << "z " << z;
    EXPECT_EQ(sim.collisions(), 0) << "z " << z << ": " << sim.lastCollisionLink();
    std::printf("ik grasp cycle (block z %.3f): %.3f s simulated, %d collisions\n", z, end,
                sim.collisions());
  }
}

TEST(ArmGrasp, IkWithDriftedBaseMisses) {
  ShelfScene s(1.075);
  const Pose2 drifted{0.03, 0.0, 0.0};  // the base is 3 cm further along the aisle than believed
  const ArmCommand hold{toJointArray(preset(s.params.basket)), s.params.finger_open_m, {}, 0.0};
  ArmSim sim(s.model, s.physics, s.world, preset(s.params.basket), s.params.finger_open_m);
  GraspMachine m(s.model, s.params, hold, 99);
  runGrasp(m, sim, s.request(), drifted);
  ASSERT_EQ(sim.graspOutcomes().size(), 1u);
  EXPECT_EQ(sim.graspOutcomes()[0].reason, "miss");
  EXPECT_FALSE(m.lastGraspBelieved());  // the gripper closed on nothing, and knows it
  EXPECT_EQ(sim.blockFates()[0], BlockFate::OnShelf);
}

TEST(ArmGrasp, UnreachableBlockIsReportedAndTheArmStowed) {
  ShelfScene s(1.075);
  GraspRequest far = s.request();
  far.block_base_m.y() = 2.0;
  const ArmCommand hold{toJointArray(preset(s.params.basket)), s.params.finger_open_m, {}, 0.0};
  ArmSim sim(s.model, s.physics, s.world, preset(s.params.basket), s.params.finger_open_m);
  s.params.ik_restarts = 3;
  GraspMachine m(s.model, s.params, hold, 5);
  runGrasp(m, sim, far, s.base);
  EXPECT_EQ(names(m), (std::vector<std::string>{"stop", "arm_out", "unreachable", "arm_to_basket",
                                                "drop", "move"}));
  EXPECT_EQ(m.attempts(), 0);
  EXPECT_TRUE(sim.graspOutcomes().empty());
}

// A block on the low board 0.19 m behind the front, 0.64 m to the left: out of the arm's reach
// with the torso at full lift, and a swing from arm_out to the pre-grasp point that crosses
// the board for many IK solutions. Given the store's solids and a free torso, every seed's
// plan keeps clear and the grasp succeeds; without the solids some seed's swing hits.
TEST(ArmGrasp, IkPlanKeepsClearOfTheBoardsGivenTheSolids) {
  int hit_without = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (bool given : {true, false}) {
      ShelfScene s(0.575);
      s.world.blocks[0].center_m[1] = 0.64;
      GraspRequest req = s.request();
      req.move_torso = true;
      if (given) {
        StorePlan plan;
        plan.shelves = s.world.shelves;
        const Eigen::Isometry3d to_base(Eigen::Translation3d(0.0, 0.0, -s.model.base_height_m));
        for (const SolidBox& b : worldSolids(plan, 0.03))
          req.obstacles_base.push_back(
              makeSolidBox(to_base * b.pose, b.half_m + Eigen::Vector3d(0.015, 0.015, 0.0)));
      }
      const ArmCommand hold{toJointArray(preset(s.params.basket)), s.params.finger_open_m, {}, 0.0};
      ArmSim sim(s.model, s.physics, s.world, preset(s.params.basket), s.params.finger_open_m);
      GraspMachine m(s.model, s.params, hold, seed);
      runGrasp(m, sim, req, s.base);
      ASSERT_FALSE(sim.graspOutcomes().empty())
          << "seed " << seed << " given " << given << " " << names(m)[2];
      if (given) {
        EXPECT_TRUE(sim.graspOutcomes()[0].success)
            << "seed " << seed << ": " << sim.graspOutcomes()[0].reason;
        EXPECT_EQ(sim.collisions(), 0) << "seed " << seed << ": " << sim.lastCollisionLink();
      } else {
        hit_without += sim.graspOutcomes()[0].reason == "collision";
      }
    }
  }
  EXPECT_GT(hit_without, 0);
}

}  // namespace
}  // namespace ab
