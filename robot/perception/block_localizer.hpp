// From a blob's centroid to a block position in the world: the pixel's ray, from the camera pose
// the robot believes it has (its own pose estimate + the head joints it commanded), meets the
// horizontal plane of a block centre on one of the shelf boards of the store plan. So odometry
// errors become localisation errors, as on the real robot.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "robot/api/store_plan.hpp"
#include "robot/camera/camera_model.hpp"
#include "robot/camera/head_kinematics.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/perception/perception_params.hpp"

namespace ab {

struct BlockSighting {
  Eigen::Vector3d position_m;  // block centre estimate, world frame
  double range_m = 0.0;        // camera to the estimate
};

class BlockLocalizer {
 public:
  // `plan`: the store's shelves, which the robot is given as its prior map (shelf footprints and
  // board heights; never the blocks).
  BlockLocalizer(const StorePlan& plan, const CameraParams& camera, const PerceptionParams& params);

  // The nearest point along the pixel's ray at a block-centre height (board top + size / 2)
  // that lies inside that shelf unit's footprint; nullopt if the ray meets none within
  // params.max_range_m.
  std::optional<BlockSighting> locate(const Pose2& believed_base, const HeadJoints& joints,
                                      double u_px, double v_px) const;

  const PinholeIntrinsics& intrinsics() const { return k_; }

 private:
  struct Level {
    Eigen::Vector2d center;
    double cos_yaw, sin_yaw;
    Eigen::Vector2d half_size;
    double z_m;
  };
  std::vector<Level> levels_;
  PinholeIntrinsics k_;
  double max_range_m_;
};

}  // namespace ab
