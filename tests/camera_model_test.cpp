// The pinhole model and the TIAGo head chain against hand-computed numbers.
#include "robot/camera/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot/camera/head_kinematics.hpp"

namespace ab {
namespace {

// URDF sums at full lift (0.35 m): height 0.0985 + 0.193 + 0.6 + 0.35 + 0.098 + 0.0802 and
// forward offset -0.054 + 0.182 + 0.005 + 0.107 from the base centre.
constexpr double kHeight_m = 1.4197;
constexpr double kForward_m = 0.24;

TEST(CameraModel, FocalLengthFromTheSeedCamera) {
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(CameraParams{});
  EXPECT_NEAR(k.f_px, 120.0 / std::tan(1.0), 1e-9);  // 77.063 px
  EXPECT_DOUBLE_EQ(k.cx_px, 120.0);
  EXPECT_DOUBLE_EQ(k.cy_px, 67.5);
}

TEST(CameraModel, HeadChainPutsTheCameraOnTheLiftedTorso) {
  const Eigen::Isometry3d cam = cameraInWorld({2.0, 1.0, std::numbers::pi / 2}, {0.35, 0.0, 0.0});
  // Facing +y: forward offset goes to +y; optical axis along +y, image right = +x (east is on
  // the right when facing north), down = -z.
  EXPECT_NEAR(cam.translation().x(), 2.0, 1e-12);
  EXPECT_NEAR(cam.translation().y(), 1.0 + kForward_m, 1e-12);
  EXPECT_NEAR(cam.translation().z(), kHeight_m, 1e-12);
  EXPECT_TRUE(cam.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(cam.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(cam.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

TEST(CameraModel, TiltDownAndPanLeftMoveTheAxis) {
  // Tilt -0.3 rad: the axis points 0.3 rad below the horizon; pan +0.5: 0.5 rad to the left.
  const Eigen::Isometry3d cam = cameraInWorld({0, 0, 0}, {0.2, 0.5, -0.3});
  const Eigen::Vector3d z = cam.linear().col(2);
  EXPECT_NEAR(std::asin(z.z()), -0.3, 1e-12);
  EXPECT_NEAR(std::atan2(z.y(), z.x()), 0.5, 1e-12);
}

TEST(CameraModel, ProjectionOfHandPlacedPoints) {
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(CameraParams{});
  const Eigen::Isometry3d cam = cameraInWorld({0, 0, 0}, {0.35, 0.0, 0.0});
  // 2 m ahead at eye level: the principal point.
  auto uv = projectPoint(k, cam, {kForward_m + 2.0, 0.0, kHeight_m});
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 120.0, 1e-9);
  EXPECT_NEAR(uv->y(), 67.5, 1e-9);
  // 45 degrees to the left and 0.5 m below at 2 m depth: u = cx - f, v = cy + f / 4.
  uv = projectPoint(k, cam, {kForward_m + 2.0, 2.0, kHeight_m - 0.5});
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 120.0 - k.f_px, 1e-9);
  EXPECT_NEAR(uv->y(), 67.5 + 0.25 * k.f_px, 1e-9);
  EXPECT_FALSE(projectPoint(k, cam, {kForward_m - 1.0, 0.0, kHeight_m}));  // behind
  // The ray through that pixel points back at the point.
  const Eigen::Vector3d d = pixelRay(k, cam, uv->x(), uv->y());
  EXPECT_TRUE(d.isApprox(Eigen::Vector3d(2.0, 2.0, -0.5).normalized(), 1e-12));
}

}  // namespace
}  // namespace ab
