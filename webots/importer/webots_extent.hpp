// World-frame extents of Webots geometry: a primitive (Box, Cylinder, Sphere, Capsule) placed by
// the full 3D transform of its node chain becomes a world-axis box; when the primitive is a box
// whose rotation keeps one of its own axes vertical it also keeps its exact footprint (its own
// horizontal sizes and the yaw of the first), so a wall turned 30 degrees is not inflated.
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace ab {

// Webots R2022b and later: Cylinder and Capsule axes are the node's local z.
struct Footprint {
  double size_x_m = 0.0;  // along the footprint's own x (at yaw_rad)
  double size_y_m = 0.0;
  double yaw_rad = 0.0;  // in (-pi/2, pi/2]; 0 for boxes turned by a multiple of a quarter turn
};

class Extent {
 public:
  bool empty() const { return empty_; }
  Eigen::Vector3d lo() const { return lo_; }
  Eigen::Vector3d hi() const { return hi_; }
  Eigen::Vector3d center() const { return 0.5 * (lo_ + hi_); }
  Eigen::Vector3d size() const { return hi_ - lo_; }
  // The oriented footprint when the extent is one vertical-axis box, else none.
  const std::optional<Footprint>& footprint() const { return footprint_; }

  // A box of `size` centred at `center` in the frame `pose` (rotation, translation, scale).
  void addBox(const Eigen::Affine3d& pose, const Eigen::Vector3d& center,
              const Eigen::Vector3d& size);
  void add(const Extent& other);

 private:
  void grow(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

  bool empty_ = true;
  int parts_ = 0;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero(), hi_ = Eigen::Vector3d::Zero();
  std::optional<Footprint> footprint_;
};

// The local axis (0, 1, 2) that `rotation` maps closest to world up (+z or -z) and its sign.
struct UpAxis {
  int axis = 2;
  double sign = 1.0;
  bool exact = true;  // maps onto the vertical within 1e-6
};
UpAxis upAxis(const Eigen::Matrix3d& rotation);

}  // namespace ab
