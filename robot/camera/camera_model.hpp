// The pinhole model of the head camera: intrinsics from CameraParams, projection of world points
// to pixels and back-projection of pixels to world rays. Pure maths (no GL), so the robot's
// perception and the renderer share it.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "robot/api/camera_params.hpp"

namespace ab {

// Square pixels, principal point at the image centre. Image coordinates (u right, v down) in
// pixels; pixel (col, row) covers [col, col+1) x [row, row+1).
struct PinholeIntrinsics {
  int width_px = 240;
  int height_px = 135;
  double f_px = 0.0;  // focal length: (width / 2) / tan(hfov / 2)
  double cx_px = 0.0;
  double cy_px = 0.0;

  static PinholeIntrinsics fromParams(const CameraParams& params);
};

// Where world point `p` appears, for the camera's optical frame `world_camera` (x right, y down,
// z forward); nullopt when it is behind the camera (z <= 1 mm). The result may lie outside the
// image.
std::optional<Eigen::Vector2d> projectPoint(const PinholeIntrinsics& k,
                                            const Eigen::Isometry3d& world_camera,
                                            const Eigen::Vector3d& p);

// The unit direction, in the world, of the ray through image point (u, v).
Eigen::Vector3d pixelRay(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera,
                         double u_px, double v_px);

}  // namespace ab
