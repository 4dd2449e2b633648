// The robot's vision loop: the registered detector's blobs in each head-camera frame,
// back-projected from the pose
// the robot believes it has onto the shelf boards of its store plan, fused into a block map.
#pragma once

#include <memory>
#include <vector>

#include "robot/api/camera_image.hpp"
#include "robot/api/components.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/camera/head_kinematics.hpp"
#include "robot/perception/blob_detector.hpp"
#include "robot/perception/block_localizer.hpp"
#include "robot/perception/block_map.hpp"
#include "robot/stack/stack_settings.hpp"

namespace ab {

class BlockPerception {
 public:
  // `plan`: the store plan the robot is given, whose shelf boards blobs are projected onto;
  // `components` gives the detector (perception.detector, checked at load).
  BlockPerception(const StorePlan& plan, const CameraParams& camera,
                  const PerceptionParams& params,
                  const Components& components = builtinComponents());

  // Detects blobs in `frame` and maps each from `believed_base` (world frame) and the head
  // joints the frame was taken with.
  void observe(const CameraImage& frame, const Pose2& believed_base);

  const std::vector<Blob>& lastBlobs() const { return blobs_; }
  // The last frame's blobs that met a shelf board, world frame, from lastPose().
  const std::vector<BlockSighting>& lastSightings() const { return sightings_; }
  const Pose2& lastPose() const { return last_pose_; }
  double lastFrame_s() const { return last_frame_s_; }
  double lastPan_rad() const { return last_pan_rad_; }  // the head pan of the last frame
  const BlockMap& map() const { return map_; }
  int frames() const { return frames_; }

 private:
  PerceptionParams params_;
  ComponentParams detector_params_;  // perception.params, the section as settings: the detector's
  std::unique_ptr<BlockDetector> detector_;
  HeadJoints head_;
  BlockLocalizer localizer_;
  BlockMap map_;
  std::vector<Blob> blobs_;
  std::vector<BlockSighting> sightings_;
  Pose2 last_pose_;
  double last_frame_s_ = -1.0;
  double last_pan_rad_ = 0.0;
  int frames_ = 0;
};

}  // namespace ab
