// Render, read the truth, add noise; see head_camera.hpp.
#include "sim/camera/head_camera.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sim/camera/block_visibility.hpp"

namespace ab {

HeadCamera::HeadCamera(CameraRenderer& renderer, const CameraSim& params, bool noise_enabled)
    : renderer_(renderer), k_(PinholeIntrinsics::fromParams(params)) {
  if (renderer.width_px() != params.width_px || renderer.height_px() != params.height_px)
    throw std::invalid_argument("HeadCamera: renderer size differs from the camera's");
  if (noise_enabled) {
    gain_ = params.exposure_gain;
    noise_std_ = params.pixel_noise_std;
  }
}

CameraImage HeadCamera::capture(const Pose2& true_base, double t_s, const HeadJoints& joints,
                                Rng& rng, std::vector<BlockView>* truth) {
  CameraImage image;
  capture(true_base, t_s, joints, rng, image, truth);
  return image;
}

void HeadCamera::capture(const Pose2& true_base, double t_s, const HeadJoints& joints, Rng& rng,
                         CameraImage& image, std::vector<BlockView>* truth) {
  renderer_.render(k_, cameraInWorld(true_base, joints), frame_);
  if (truth) *truth = visibleBlocks(frame_);
  image.t_s = t_s;
  image.width_px = frame_.width_px;
  image.height_px = frame_.height_px;
  const std::size_t n = static_cast<std::size_t>(image.width_px) * image.height_px;
  image.rgb.resize(3 * n);  // no fill when the storage already has this size: all 3n are written
  const bool noisy = noise_std_ > 0.0;
  // Local pointers and copies: byte stores may alias the members, which the compiler would
  // otherwise reload for every byte.
  const std::uint8_t* src = frame_.rgba.data();
  std::uint8_t* dst = image.rgb.data();
  const double gain = gain_, noise_std = noise_std_;
  if (gain == 1.0 && !noisy) {  // noise off: the render's RGB as it is (OpenCV's SIMD copy)
    const cv::Mat rgba(image.height_px, image.width_px, CV_8UC4, const_cast<std::uint8_t*>(src));
    cv::Mat rgb(image.height_px, image.width_px, CV_8UC3, dst);
    cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      double v = gain * src[4 * i + c];
      if (noisy) v += noise_std * rng.normal();
      dst[3 * i + c] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
    }
  }
}

}  // namespace ab
