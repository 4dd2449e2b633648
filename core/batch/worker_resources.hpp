// What a worker thread keeps between its episodes: things too costly to make per episode that
// hold no results, such as the camera renderer's OSMesa context. One per worker, never shared.
#pragma once

#include <memory>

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

 private:
  std::unique_ptr<CameraRenderer> renderer_;
};

}  // namespace ab
