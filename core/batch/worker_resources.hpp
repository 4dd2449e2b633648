// What a worker thread keeps between its episodes: things too costly to make per episode, such
// as the camera renderer's OSMesa context, and the last reach analysis (a pure function of the
// store and the robot, so reusing it changes no result). One per worker, never shared.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/camera/camera_renderer.hpp"

namespace ab {

class WorkerResources {
 public:
  // This worker's renderer for frames of this size, made on first use (and remade if an
  // episode needs another size).
  CameraRenderer& renderer(int width_px, int height_px) {
    if (!renderer_ || renderer_->width_px() != width_px || renderer_->height_px() != height_px)
      renderer_ = std::make_unique<CameraRenderer>(width_px, height_px);
    return *renderer_;
  }

  // blocks_reachable for the store and robot `key` describes (reachKey()): computed by
  // `compute` unless the previous episode of this worker had the same key.
  int reachable(const std::string& key, const std::function<int()>& compute) {
    if (key != reach_key_) {
      reach_count_ = compute();
      reach_key_ = key;
    }
    return reach_count_;
  }

 private:
  std::unique_ptr<CameraRenderer> renderer_;
  std::string reach_key_;
  int reach_count_ = 0;
};

}  // namespace ab
