// The simulated head camera: renders the true view for the robot's true base pose and head
// joints, then applies the seeded image noise (exposure gain, Gaussian pixel noise) to make the
// frame the robot's software receives. Also reports the ground truth of what was visible.
#pragma once

#include <vector>

#include "robot/api/camera_image.hpp"
#include "robot/camera/head_kinematics.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/rng/rng.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "sim/scenario/robot_params.hpp"
#include "sim/score/detection_score.hpp"

namespace ab {

class HeadCamera {
 public:
  // `renderer` (with the episode's scene loaded) must outlive the camera; its size must match
  // `params`. `noise_enabled` is the robot's master noise switch.
  HeadCamera(CameraRenderer& renderer, const CameraSim& params, bool noise_enabled);

  // The frame at `t_s`. Noise draws come from `rng` (the episode's Stream::Camera generator),
  // one normal per channel per pixel, only when pixel noise is on. `truth` (optional) receives
  // the blocks visible in the noise-free render.
  CameraImage capture(const Pose2& true_base, double t_s, const HeadJoints& joints, Rng& rng,
                      std::vector<BlockView>* truth = nullptr);
  // The same frame written into `out`, whose pixel storage is reused when it already has the
  // camera's size (a caller that keeps one image saves an allocation and a fill per frame).
  // Every field of `out` that capture sets is overwritten; the bytes equal the by-value form's.
  void capture(const Pose2& true_base, double t_s, const HeadJoints& joints, Rng& rng,
               CameraImage& out, std::vector<BlockView>* truth = nullptr);

  const PinholeIntrinsics& intrinsics() const { return k_; }

 private:
  CameraRenderer& renderer_;
  PinholeIntrinsics k_;
  double gain_ = 1.0;
  double noise_std_ = 0.0;
  RenderedFrame frame_;  // reused between captures
};

}  // namespace ab
