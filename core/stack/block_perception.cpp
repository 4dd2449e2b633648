// The robot's vision loop; see block_perception.hpp.
#include "core/stack/block_perception.hpp"

namespace ab {

World storePlan(const World& world) {
  World plan = world;
  plan.blocks.clear();
  plan.items.clear();
  return plan;
}

BlockPerception::BlockPerception(const World& world, const CameraParams& camera,
                                 const PerceptionParams& params)
    : params_(params),
      head_(headJoints(camera)),
      localizer_(storePlan(world), camera, params),
      map_(params.fuse_radius_m) {}

void BlockPerception::observe(const CameraImage& frame, const Pose2& believed_base) {
  ++frames_;
  blobs_ = detectBlobs(frame, params_);
  for (const Blob& b : blobs_)
    if (const auto s = localizer_.locate(believed_base, head_, b.u_px, b.v_px)) map_.add(*s);
}

}  // namespace ab
