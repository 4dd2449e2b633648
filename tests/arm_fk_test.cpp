// Forward kinematics of the TIAGo arm against values derived independently from the URDF, and
// the analytic grasp-point Jacobian against central finite differences.
#include <gtest/gtest.h>

#include "robot/arm/arm_kinematics.hpp"

namespace ab {
namespace {

// One reference pose: position (m) and unit quaternion (x, y, z, w) in base_link.
struct RefPose {
  double p[3];
  double q[4];
};
struct RefCase {
  double torso_m;
  double arm[7];
  RefPose arm_3_link, arm_7_link, grasp;
};

// Derived with tests/urdf_fk_reference.py, which parses the Webots TIAGo's URDF itself
// (xml.etree) and composes every joint's <origin> (Trans(xyz)·Rz(y)Ry(p)Rx(r)) and its motion
// about the normalised <axis> (Rodrigues) in plain Python floats, independent of this code and
// of Eigen:
//   urdf_fk_reference.py tiago-webots.urdf TORSO Q1,...,Q7 arm_3_link arm_7_link front@-0.1741
// (front@-0.1741 is the point (0, 0, −0.1741) of the gripper's `front` frame: the grasp point).
const RefCase kCases[] = {
    {0.35,
     {1.3, -0.2, 0, -0.2, 0, 0, 0},  // the reference project's arm_out preset
     {{0.3132765552980028, -0.024340120337678833, 0.94561910029382024},
      {-0.085505160972862246, -0.62714908223135968, -0.10450030020620071, 0.76710663102347243}},
     {{0.81753606009526991, -0.16437988950409366, 0.90233006496698331},
      {0.56293303787611948, 0.42795325602138384, 0.42786152531482241, 0.56293598275783763}},
     {{1.0659590524671529, -0.23337081031585852, 0.90231187211640462},
      {-0.7006011748862494, 0.09551569064536039, 0.7006599783982711, 0.095448107678888255}}},
    {0.2,
     {2.68, 0.3, -1, -0.32, -2.07, 1.2, 2.07},  // grab_high at a lower torso
     {{0.17933848314758372, 0.21104566393378321, 0.83984906375990998},
      {0.69992004545846886, -0.39725763113571766, 0.032424421151766379, 0.59266091602435367}},
     {{0.46242473806983825, 0.59664655831778324, 1.0405223177318863},
      {-0.50353506346175581, -0.71277471618634625, -0.42028230764724767, 0.24853053274948636}},
     {{0.48020646694147784, 0.81564769456050823, 0.90562960826556038},
      {0.12145002350141404, 0.47291844809081696, -0.86006276997232567, 0.14795291465331054}}},
    {0.0,
     {1.6, 1.02, 0, 2.29, -2.07, 1.39, 2.07},  // basket preset, torso down
     {{0.27429854023810191, 0.038310945746629368, 0.68966367084811364},
      {0.013992199331604687, -0.96220466123485482, 0.0039372438558600035, 0.27193915931068574}},
     {{0.51775536983499304, 0.045393748542353132, 0.57431994570795808},
      {-0.62072916022296831, -0.57313908832383231, 0.52740160719060014, 0.089746530946812245}},
     {{0.32242272158640817, -0.081750030518121353, 0.46407772784723261},
      {0.4363874091590132, 0.30947292401495791, 0.84419211834362151, 0.033648265269184567}}},
    {0.1,
     {0.5, -1.2, 1.0, 1.5, -1.0, 0.7, -1.8},  // arbitrary
     {{0.19563669076243784, -0.11509873463405704, 0.62998250380245457},
      {-0.15859253137467577, -0.093998650200133857, -0.034751785350848462, 0.9822448656865832}},
     {{-0.082098099905730526, -0.18566765941446259, 0.32151532588279624},
      {0.11873595998759796, -0.62499046217255361, -0.52046711418005331, 0.56956358473505742}},
     {{-0.29752004031814872, -0.052803715810129132, 0.37065075814189924},
      {-0.034712894235277375, 0.77076790880568413, -0.35797969376573385, 0.52589198946220395}}},
    {0.3,
     {0.07, -1.5, -3.46, -0.32, 2.07, -1.39, 2.07},  // joint limits
     {{0.13164433341491918, -0.11594604289244234, 0.82412419908868539},
      {-0.029444639242175562, 0.019728092118829966, 0.61370981621168197, 0.78873574604342156}},
     {{0.15809177129716825, -0.05803445782796833, 0.30930136991074175},
      {0.69857849802866723, -0.46062908382908269, -0.10514066972587983, 0.53735869658207391}},
     {{-0.0074191553667211363, -0.22662807320866873, 0.20607319240013705},
      {-0.30562087731249088, 0.45431880734354041, 0.16825268405407115, 0.8196836798139191}}},
};

void expectPose(const Eigen::Isometry3d& t, const RefPose& ref, const char* what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.translation()[k], ref.p[k], 1e-9) << what << " p" << k;
  const Eigen::Quaterniond want(ref.q[3], ref.q[0], ref.q[1], ref.q[2]);
  // Same rotation: |<q, q_ref>| = 1 (either sign); 1e-9 in angle ≈ 1e-18 in 1 − |dot|, so
  // compare rotation matrices instead.
  EXPECT_LT((t.linear() - want.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-9) << what;
}

JointVector joints(const RefCase& c) {
  JointVector q;
  q[0] = c.torso_m;
  for (int i = 0; i < 7; ++i) q[i + 1] = c.arm[i];
  return q;
}

TEST(ArmFk, MatchesIndependentUrdfChain) {
  const ArmModel model = tiagoSteelArm();
  for (const RefCase& c : kCases) {
    const ArmFrames f = forwardKinematics(model, joints(c));
    expectPose(f.link[3], c.arm_3_link, "arm_3_link");
    expectPose(f.link[7], c.arm_7_link, "arm_7_link");
    expectPose(f.grasp, c.grasp, "grasp");
  }
}

TEST(ArmFk, TorsoLiftsEverythingStraightUp) {
  const ArmModel model = tiagoSteelArm();
  JointVector q = joints(kCases[3]);
  const ArmFrames low = forwardKinematics(model, q);
  q[0] += 0.2;
  const ArmFrames high = forwardKinematics(model, q);
  const Eigen::Vector3d d = high.grasp.translation() - low.grasp.translation();
  EXPECT_NEAR(d.x(), 0.0, 1e-12);
  EXPECT_NEAR(d.y(), 0.0, 1e-12);
  EXPECT_NEAR(d.z(), 0.2, 1e-12);
}

TEST(ArmFk, LimitsAndSpeedsAreTheUrdfs) {
  const ArmModel model = tiagoSteelArm();
  EXPECT_EQ(model.joints[0].name, "torso_lift_joint");
  EXPECT_TRUE(model.joints[0].prismatic);
  EXPECT_DOUBLE_EQ(model.joints[0].upper, 0.35);
  EXPECT_DOUBLE_EQ(model.joints[0].velocity, 0.07);
  EXPECT_DOUBLE_EQ(model.joints[1].lower, 0.07);
  EXPECT_DOUBLE_EQ(model.joints[1].upper, 2.68);
  EXPECT_DOUBLE_EQ(model.joints[1].velocity, 1.95);
  EXPECT_DOUBLE_EQ(model.joints[7].velocity, 1.76);
  for (const JointSpec& j : model.joints) EXPECT_NEAR(j.axis.norm(), 1.0, 1e-15) << j.name;
}

TEST(ArmJacobian, MatchesCentralDifferences) {
  const ArmModel model = tiagoSteelArm();
  for (const RefCase& c : kCases) {
    const JointVector q = joints(c);
    const ArmFrames f = forwardKinematics(model, q);
    const GraspJacobian j = graspJacobian(model, f);
    const double h = 1e-6;
    for (int i = 0; i < kArmJointCount; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const ArmFrames fp = forwardKinematics(model, qp), fm = forwardKinematics(model, qm);
      const Eigen::Vector3d v = (fp.grasp.translation() - fm.grasp.translation()) / (2 * h);
      // Angular velocity from the rotation difference: R(q+h) R(q−h)ᵀ ≈ exp([2h ω]×).
      const Eigen::AngleAxisd d(fp.grasp.linear() * fm.grasp.linear().transpose());
      const Eigen::Vector3d w = d.axis() * d.angle() / (2 * h);
      EXPECT_LT((j.col(i).head<3>() - v).norm(), 1e-7) << "joint " << i;
      EXPECT_LT((j.col(i).tail<3>() - w).norm(), 1e-7) << "joint " << i;
    }
  }
}

}  // namespace
}  // namespace ab
