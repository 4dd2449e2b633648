// What a worker thread keeps between its episodes: things too costly to make per episode, such
// as the camera renderer's OSMesa context, and the reach analysis (a pure function of the store
// and the robot, so reusing it changes no result): the batch's shared ReachCache when it has one,
// else this worker's last. One per worker, never shared (the ReachCache is, and is thread-safe).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "sim/camera/camera_renderer.hpp"
#include "sim/grading/reach_cache.hpp"

namespace ab {

class WorkerResources {
 public:
  WorkerResources() = default;
  // A worker of a batch whose reach analyses `shared` keeps.
  explicit WorkerResources(std::shared_ptr<ReachCache> shared) : shared_(std::move(shared)) {}

  // This worker's renderer for frames of this size, made on first use (and remade if an
  // episode needs another size).
  CameraRenderer& renderer(int width_px, int height_px) {
    if (!renderer_ || renderer_->width_px() != width_px || renderer_->height_px() != height_px)
      renderer_ = std::make_unique<CameraRenderer>(width_px, height_px);
    return *renderer_;
  }

  // Called on the worker's thread after each episode: the GL context is then current nowhere,
  // so these resources may be destroyed, or used next, on any thread.
  void releaseThread() {
    if (renderer_) renderer_->release();
  }

  // blocks_reachable for the store and robot `key` describes (reachKey()): computed by
  // `compute` unless the batch already has it (or, without a shared cache, unless the previous
  // episode of this worker had the same key).
  int reachable(const std::string& key, const std::function<int()>& compute) {
    if (shared_) return shared_->count(key, compute);
    if (key != reach_key_) {
      reach_count_ = compute();
      reach_key_ = key;
    }
    return reach_count_;
  }

 private:
  std::unique_ptr<CameraRenderer> renderer_;
  std::shared_ptr<ReachCache> shared_;
  std::string reach_key_;
  int reach_count_ = 0;
};

}  // namespace ab
