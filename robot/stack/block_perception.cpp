// The robot's vision loop; see block_perception.hpp.
#include "robot/stack/block_perception.hpp"

#include <stdexcept>
#include <string>

namespace ab {

BlockPerception::BlockPerception(const StorePlan& plan, const CameraParams& camera,
                                 const PerceptionParams& params, const Components& components)
    : params_(params),
      detector_params_(partParams(params.params, params)),
      detector_(
          components.detectors.make("block detector", params.detector, {camera, detector_params_})),
      head_(headJoints(camera)),
      localizer_(plan, camera, params),
      map_(params.fuse_radius_m) {}

void BlockPerception::observe(const CameraImage& frame, const Pose2& believed_base) {
  ++frames_;
  last_pose_ = believed_base;
  last_frame_s_ = frame.t_s;
  HeadJoints head = head_;
  head.pan_rad = frame.head_pan_rad;
  head.tilt_rad = frame.head_tilt_rad;
  last_pan_rad_ = head.pan_rad;
  try {
    blobs_ = detector_->detect(frame);
  } catch (const std::exception& e) {
    throw std::runtime_error("block detector '" + params_.detector + "': " + e.what());
  }
  sightings_.clear();
  for (const Blob& b : blobs_)
    if (const auto s = localizer_.locate(believed_base, head, b.u_px, b.v_px)) {
      map_.add(*s);
      sightings_.push_back(*s);
    }
}

}  // namespace ab
