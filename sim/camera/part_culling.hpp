// Conservative culling of the scene's parts (boxes) for one view, so the renderer draws only what
// can show. A part is skipped only when it cannot change a pixel: it lies outside the view
// volume, or every fragment it could produce is farther, by more than the depth buffer resolves,
// than the camera-facing face of an occluder box on the same pixel ray.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "robot/camera/camera_model.hpp"
#include "sim/camera/scene_mesh.hpp"

namespace ab {

// The pinhole camera's view volume between two depths, widened by a small pixel margin.
class ViewFrustum {
 public:
  ViewFrustum(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera, double near_m,
              double far_m);

  // True when no point of `box` (world frame) is inside the volume.
  bool excludes(const Eigen::AlignedBox3d& box) const;

 private:
  Eigen::Matrix<double, 6, 4> planes_;  // a point p is inside when planes_ * (p, 1) >= 0
};

// How far apart a hidden part and the face hiding it must be, for one projection.
struct CullingTolerances {
  // At eye depth z, fragments depth_per_m * z^2 apart surely compare as ordered in the 24-bit
  // depth buffer.
  double depth_per_m = 0.0;
  // Angle between a fragment's pixel ray and the true solid's that the test must tolerate.
  double ray_angle_rad = 0.0;
  // Interpolated depth is the depth of the triangle's plane a little off the pixel's ray: off by
  // this angle, which moves the depth along the ray by angle * t^2 / d for a plane at distance d
  // from the camera and t along the ray (much, for planes seen edge-on).
  double plane_angle_rad = 0.0;
  // Length along a pixel ray per unit of eye depth, at most (rays at the image corners).
  double ray_per_depth = 1.0;

  static CullingTolerances forView(const PinholeIntrinsics& k, double near_m, double far_m);
};

// What the occlusion test needs to know about a part, seen from the camera.
struct CullTarget {
  Eigen::AlignedBox3d bounds_m;
  double nearest_m = 0.0;   // from the camera to the bounds
  double farthest_m = 0.0;  // from the camera to the bounds' farthest corner
  // From the camera to the nearest plane of the part's faces that look at it: small for a face
  // seen edge-on, whose interpolated depth is then unreliable.
  double facing_plane_m = 0.0;

  static CullTarget of(const MeshPart& part, const Eigen::Vector3d& camera_m);
};

// A rectangular face of an occluder box that looks at the camera.
class OccluderFace {
 public:
  // The faces of `box_part` (an occluder) whose planes the camera is in front of by at least
  // kMinCameraDistance_m, appended to `out`. Near faces are left out so that whatever the face
  // hides lies beyond the near plane.
  static void cameraFacing(const MeshPart& box_part, const Eigen::Vector3d& camera_m,
                           std::vector<OccluderFace>& out);
  static constexpr double kMinCameraDistance_m = 0.25;

  // True when every pixel ray from the camera through the target's bounds crosses this face
  // before reaching them, with margins: the crossings stay inside the face by more than the
  // rasteriser's sub-pixel snapping moves them, and along each ray the target lies farther
  // beyond the crossing than the interpolated depths of the face and of the target's faces can
  // be off, plus the depth buffer's resolution.
  bool hides(const CullTarget& target, const CullingTolerances& tol) const;
  // How far `box` lies beyond the face's plane, at its nearest (negative: not wholly beyond).
  double leastBeyond(const Eigen::AlignedBox3d& box) const;

 private:
  Eigen::Vector3d camera_m_;
  Eigen::Vector3d center_m_;       // of the face
  Eigen::Vector3d normal_;         // unit, towards the camera's side
  Eigen::Vector3d axis1_, axis2_;  // unit, in the face's plane
  double half1_m_ = 0.0, half2_m_ = 0.0;
  double camera_distance_m_ = 0.0;  // of the camera from the face's plane
};

// visible[i] (resized to parts.size()) says whether parts[i] must be drawn for this view; the
// result is the number of parts to draw. `faces` is scratch space, reused between calls.
std::size_t cullParts(const std::vector<MeshPart>& parts, const PinholeIntrinsics& k,
                      const Eigen::Isometry3d& world_camera, double near_m, double far_m,
                      std::vector<OccluderFace>& faces, std::vector<std::uint8_t>& visible);

}  // namespace ab
