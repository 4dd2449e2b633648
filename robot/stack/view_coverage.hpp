// What the head camera has looked at: the front strips of the store plan's shelf units (where
// blocks stand), each cell marked seen once a frame had it within range and field of view from
// its open side. Unseen strips are the camera's frontiers: lidar alone maps a 15 m aisle from
// its end, long before the camera (blocks are found within a few metres) has seen its shelves.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/api/camera_params.hpp"
#include "robot/api/store_plan.hpp"
#include "robot/geom/grid_map.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/mapping/cell_map.hpp"

namespace ab {

class ViewCoverage {
 public:
  // Strip cells: centres inside a unit's footprint within strip_depth_m of its front face.
  ViewCoverage(const StorePlan& plan, const GridGeometry& geometry, const CameraParams& camera,
               double range_m, double strip_depth_m = 0.25);

  // One frame from `base` (world frame) with the head panned by `pan_rad`: marks the strip
  // cells within range_m of the camera, inside 90 % of its horizontal field of view, on the
  // front side of their face. Occlusion is ignored (aisles are open between the fronts).
  void observe(const Pose2& base, double pan_rad);
  // Whether a frame from `base` with the head panned by `pan_rad` would mark a strip cell seen
  // (observe's test, nothing marked): what the camera can still add to the coverage from there.
  bool wouldSee(const Pose2& base, double pan_rad) const;

  // `lidar` with the unseen strip cells as Unknown: frontier search then finds the aisle beside
  // them as it finds the edge of the unmapped floor.
  CellMap explorationMap(const CellMap& lidar) const;
  double coverage() const;  // seen strip cells / strip cells (1 without shelves)

 private:
  struct StripCell {
    std::size_t index;
    Eigen::Vector2d center_m;
    Eigen::Vector2d normal;  // the face's outward normal
  };
  // The camera's place and view axis in the plane for a frame from `base` with pan `pan_rad`.
  struct ViewRay {
    Eigen::Vector2d cam, axis;
    double cos_half;
  };
  ViewRay viewFrom(const Pose2& base, double pan_rad) const;
  bool inView(const ViewRay& ray, const StripCell& cell) const;

  std::vector<StripCell> cells_;
  std::vector<std::uint8_t> seen_;
  std::vector<std::size_t> unseen_;  // indices into cells_ of the cells not seen yet, in order
  double half_fov_rad_;
  double range_m_;
};

}  // namespace ab
