// Frustum and occluder-face tests for the renderer's parts; see part_culling.hpp.
#include "sim/camera/part_culling.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ab {
namespace {

// Every tolerance below is several times the error it covers, so the culling stays on the safe
// side; it only decides what is skipped, never what a drawn pixel looks like.
constexpr double kFrustumMargin_px = 2.0;  // the view volume is widened by this much
constexpr double kMinGap_m = 1e-4;         // absolute slack on distances (float vertices: ~1e-6 m)
// Depth: a hidden fragment must be at least this many steps of the 24-bit depth buffer behind the
// face's (float interpolation of depth is good to a few steps).
constexpr double kDepthSteps = 64.0;
// Rays: llvmpipe snaps vertices to 1/256 pixel, so a fragment's pixel centre may lie 1/512 pixel
// outside its triangle, and one of the face's as far inside; together 1/256 pixel. A pixel spans
// at least 1 / f_px radians, so the angle is below (1/256) / f_px; the test allows this much more.
constexpr double kSnapSafety = 4.0;
// Interpolated depth: the plane through a triangle's corners, some of which the clipper made at
// the near plane with ~1e-3 pixel error; the test allows the plane to be off by this much.
constexpr double kPlaneError_px = 0.02;
// Faces thinner than this are edges of thin panels: they hide little and would cost tests.
constexpr double kMinFaceHalf_m = 0.1;

// Whether crossings spanning [lo, hi] along one face axis stay inside [-half, half] for every ray
// turned by up to the tolerated angle. Turning a ray by angle a moves its crossing along the axis
// by up to a * run * sqrt(1 + (offset / hc)^2), where run (<= turn_m / a) is the ray's length to
// the face and offset the crossing's distance along the axis from the camera's foot: oblique rays
// move more. Only crossings near an edge matter for it, and their offsets are bounded tighter.
bool fitsWithSlack(double lo, double hi, double foot, double half, double hc, double turn_m) {
  auto slack = [&](double offset) { return turn_m * std::hypot(1.0, offset / hc) + kMinGap_m; };
  const double anywhere = slack(std::max(std::abs(lo - foot), std::abs(hi - foot)));
  const bool high_ok =
      hi <= half - anywhere ||
      hi <= half - slack(std::max(std::abs(half - anywhere - foot), std::abs(hi - foot)));
  const bool low_ok =
      lo >= -half + anywhere ||
      lo >= -half + slack(std::max(std::abs(-half + anywhere - foot), std::abs(lo - foot)));
  return high_ok && low_ok;
}

}  // namespace

ViewFrustum::ViewFrustum(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera,
                         double near_m, double far_m) {
  // In the optical frame (x right, y down, z forward), u = f x / z + cx lies in [0, width] and
  // v = f y / z + cy in [0, height]: half-spaces through the camera centre, widened by the margin.
  const double f = k.f_px, m = kFrustumMargin_px;
  const Eigen::Vector3d side[4] = {{f, 0.0, k.cx_px + m},
                                   {-f, 0.0, k.width_px + m - k.cx_px},
                                   {0.0, f, k.cy_px + m},
                                   {0.0, -f, k.height_px + m - k.cy_px}};
  const Eigen::Matrix3d r = world_camera.linear();
  const Eigen::Vector3d t = world_camera.translation();
  auto set = [&](int row, const Eigen::Vector3d& normal_cam, double offset) {
    const Eigen::Vector3d n = r * normal_cam;  // a_cam . R^T (p - t) = (R a_cam) . (p - t)
    planes_.row(row) << n.transpose(), offset - n.dot(t);
  };
  for (int i = 0; i < 4; ++i) set(i, side[i], 0.0);
  set(4, Eigen::Vector3d::UnitZ(), -(near_m - kMinGap_m));  // z >= near
  set(5, -Eigen::Vector3d::UnitZ(), far_m + kMinGap_m);     // z <= far
}

bool ViewFrustum::excludes(const Eigen::AlignedBox3d& box) const {
  const Eigen::Vector3d c = box.center(), h = 0.5 * box.sizes();
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d n = planes_.row(i).head<3>().transpose();
    // The box corner farthest along n: if even it is outside, the whole box is.
    if (n.dot(c) + n.cwiseAbs().dot(h) + planes_(i, 3) < 0.0) return true;
  }
  return false;
}

void OccluderFace::cameraFacing(const MeshPart& box_part, const Eigen::Vector3d& camera_m,
                                std::vector<OccluderFace>& out) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(box_part.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d& half = box_part.half_m;
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    if (half[a1] < kMinFaceHalf_m || half[a2] < kMinFaceHalf_m) continue;
    for (const double sign : {-1.0, 1.0}) {
      OccluderFace face;
      face.normal_ = sign * r.col(axis);
      face.center_m_ = box_part.center_m + half[axis] * face.normal_;
      face.camera_distance_m_ = face.normal_.dot(camera_m - face.center_m_);
      if (face.camera_distance_m_ < kMinCameraDistance_m) continue;
      face.camera_m_ = camera_m;
      face.axis1_ = r.col(a1);
      face.axis2_ = r.col(a2);
      face.half1_m_ = half[a1];
      face.half2_m_ = half[a2];
      out.push_back(face);
    }
  }
}

CullingTolerances CullingTolerances::forView(const PinholeIntrinsics& k, double near_m,
                                             double far_m) {
  // Window depth is f (1 - n / z) / (f - n), so one step 2^-24 spans z^2 (f - n) / (f n) in z.
  CullingTolerances tol;
  tol.depth_per_m = kDepthSteps * std::ldexp(1.0, -24) * (far_m - near_m) / (far_m * near_m);
  tol.ray_angle_rad = kSnapSafety / 256.0 / k.f_px;
  tol.plane_angle_rad = kPlaneError_px / k.f_px;
  const double corner_px =
      std::hypot(std::max(k.cx_px, k.width_px - k.cx_px), std::max(k.cy_px, k.height_px - k.cy_px));
  tol.ray_per_depth = std::hypot(k.f_px, corner_px) / k.f_px;
  return tol;
}

CullTarget CullTarget::of(const MeshPart& part, const Eigen::Vector3d& camera_m) {
  CullTarget t;
  t.bounds_m = part.bounds_m;
  t.nearest_m = std::sqrt(part.bounds_m.squaredExteriorDistance(camera_m));
  for (int i = 0; i < 8; ++i)
    t.farthest_m = std::max(
        t.farthest_m,
        (part.bounds_m.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - camera_m).norm());
  // In the part's own frame, a face looks at the camera when the camera is beyond its slab.
  const Eigen::Vector3d local =
      Eigen::AngleAxisd(-part.yaw_rad, Eigen::Vector3d::UnitZ()) * (camera_m - part.center_m);
  t.facing_plane_m = INFINITY;
  for (int a = 0; a < 3; ++a) {
    const double beyond = std::abs(local[a]) - part.half_m[a];
    if (beyond > 0.0) t.facing_plane_m = std::min(t.facing_plane_m, beyond);
  }
  return t;
}

double OccluderFace::leastBeyond(const Eigen::AlignedBox3d& box) const {
  const Eigen::Vector3d c = box.center(), h = 0.5 * box.sizes();
  return normal_.dot(center_m_ - c) - normal_.cwiseAbs().dot(h);  // smallest over the corners
}

bool OccluderFace::hides(const CullTarget& target, const CullingTolerances& tol) const {
  const Eigen::AlignedBox3d& box = target.bounds_m;
  const double min_beyond_m = leastBeyond(box);
  if (min_beyond_m < kMinGap_m) return false;
  // A corner `beyond` past the plane has its ray cross it at t = hc / (hc + beyond); the rays to
  // the whole box cross inside the convex hull of the corners' crossings. Face coordinates are
  // taken from the face's centre; `foot` is the camera's orthogonal projection on the face.
  const double hc = camera_distance_m_;
  const Eigen::Vector3d cam_rel = camera_m_ - center_m_;
  const double foot1 = cam_rel.dot(axis1_), foot2 = cam_rel.dot(axis2_);
  double lo1 = INFINITY, hi1 = -INFINITY, lo2 = INFINITY, hi2 = -INFINITY;  // crossings' extent
  double max_run_m = 0.0;  // farthest crossing from the camera
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
    const Eigen::Vector3d ray = p - camera_m_;
    const double t = hc / (hc + normal_.dot(center_m_ - p));
    const double e1 = foot1 + t * ray.dot(axis1_), e2 = foot2 + t * ray.dot(axis2_);
    lo1 = std::min(lo1, e1);
    hi1 = std::max(hi1, e1);
    lo2 = std::min(lo2, e2);
    hi2 = std::max(hi2, e2);
    max_run_m = std::max(max_run_m, t * ray.norm());  // |crossing - camera| is convex
  }
  // Depth, along a ray at range r to the target: a point `beyond` past the plane lies
  // r * beyond / (hc + beyond) behind the crossing, at least r * s with s from the least beyond.
  // The interpolated depths of the target's faces and of this face may be off by up to
  // r^2 * angle / (their plane's distance) (the crossing's run being <= r * hc / (hc + beyond)),
  // and the depth buffer resolves ray_per_depth * depth_per_m * r^2: errors a * r^2 + gap. The
  // margin r * s - a * r^2 - gap is concave in r, so checking the nearest and farthest r will do.
  const double s = min_beyond_m / (hc + min_beyond_m);
  const double run_per_range = hc / (hc + min_beyond_m);
  const double a = tol.plane_angle_rad / target.facing_plane_m +
                   tol.plane_angle_rad * run_per_range * run_per_range / hc +
                   tol.ray_per_depth * tol.depth_per_m;
  for (const double r : {target.nearest_m, target.farthest_m})
    if (!(r * s > a * r * r + kMinGap_m)) return false;
  const double turn_m = tol.ray_angle_rad * max_run_m;
  return fitsWithSlack(lo1, hi1, foot1, half1_m_, hc, turn_m) &&
         fitsWithSlack(lo2, hi2, foot2, half2_m_, hc, turn_m);
}

std::size_t cullParts(const std::vector<MeshPart>& parts, const PinholeIntrinsics& k,
                      const Eigen::Isometry3d& world_camera, double near_m, double far_m,
                      std::vector<OccluderFace>& faces, std::vector<std::uint8_t>& visible) {
  const ViewFrustum frustum(k, world_camera, near_m, far_m);
  const Eigen::Vector3d camera_m = world_camera.translation();
  const CullingTolerances tol = CullingTolerances::forView(k, near_m, far_m);
  faces.clear();
  // An occluder's face counts even when the occluder itself is culled: culled by the frustum, it
  // is on no pixel ray that reaches a visible part; hidden, something nearer covers it in turn.
  for (const MeshPart& part : parts)
    if (part.occluder) OccluderFace::cameraFacing(part, camera_m, faces);
  visible.assign(parts.size(), 0);
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (frustum.excludes(parts[i].bounds_m)) continue;
    // Most parts are beyond no face: only then is the target worth describing.
    std::optional<CullTarget> target;
    bool hidden = false;
    for (const OccluderFace& face : faces) {
      if (face.leastBeyond(parts[i].bounds_m) <= 0.0) continue;
      if (!target) target = CullTarget::of(parts[i], camera_m);
      if ((hidden = face.hides(*target, tol))) break;
    }
    visible[i] = hidden ? 0 : 1;
    drawn += visible[i];
  }
  return drawn;
}

}  // namespace ab
