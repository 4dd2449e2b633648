// The robot's vision loop: yellow blobs in each head-camera frame, back-projected from the pose
// the robot believes it has onto the shelf boards of its store plan, fused into a block map.
#pragma once

#include <vector>

#include "core/camera/head_kinematics.hpp"
#include "core/io/camera_image.hpp"
#include "core/perception/blob_detector.hpp"
#include "core/perception/block_localizer.hpp"
#include "core/perception/block_map.hpp"
#include "core/scenario/scenario.hpp"

namespace ab {

// The store plan the robot is given: walls, shelves and tables, never the blocks or items.
World storePlan(const World& world);

class BlockPerception {
 public:
  BlockPerception(const World& world, const CameraParams& camera, const PerceptionParams& params);

  // Detects blobs in `frame` and maps each from `believed_base` (world frame).
  void observe(const CameraImage& frame, const Pose2& believed_base);

  const std::vector<Blob>& lastBlobs() const { return blobs_; }
  const BlockMap& map() const { return map_; }
  int frames() const { return frames_; }

 private:
  PerceptionParams params_;
  HeadJoints head_;
  BlockLocalizer localizer_;
  BlockMap map_;
  std::vector<Blob> blobs_;
  int frames_ = 0;
};

}  // namespace ab
