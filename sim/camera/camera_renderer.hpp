// Headless OpenGL rendering of the store from the head camera, through OSMesa (Mesa's llvmpipe
// software rasteriser). One renderer owns one GL context and is used by one thread at a time:
// the batch runner keeps one per worker thread and reuses it across episodes, releasing it from
// the thread after each (release()), so it may be destroyed on another thread.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "robot/camera/camera_model.hpp"
#include "sim/camera/draw_runs.hpp"
#include "sim/camera/part_culling.hpp"
#include "sim/camera/scene_mesh.hpp"
#include "sim/scenario/world.hpp"

namespace ab {

// A rendered frame: RGBA, rows top to bottom. RGB is the noise-free camera image; alpha is the
// ground-truth block id of each pixel (k + 1 for target block k, 0 for anything else), so which
// blocks are visible — not hidden by shelves or out of view — comes from the depth-tested image.
struct RenderedFrame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgba;
};

class CameraRenderer {
 public:
  // Creates the OSMesa context for images of this size. Requires the llvmpipe settings of
  // llvmpipe_settings.hpp in the environment (throws std::runtime_error otherwise, and when
  // OSMesa fails).
  CameraRenderer(int width_px, int height_px);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // Uploads the store and these blocks (once per episode); replaces the previous scene.
  void loadScene(const World& world, const std::vector<Block>& blocks);

  // Renders the loaded scene seen by a camera with optical frame `world_camera` (x right, y down,
  // z forward). `k` must match the renderer's size. Parts of the scene that cannot show (outside
  // the view, or behind a shelf's back panel or a wall) are skipped: the pixels are the same as
  // drawing everything (part_culling.hpp and draw_runs.hpp say why).
  void render(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera,
              RenderedFrame& out);

  // Makes the context current on no thread (it is current on the calling thread after any
  // other call). Mesa keeps a pointer to each thread's current context and touches it at that
  // thread's next bind: a context destroyed while current on another thread leaves that thread
  // a dangling pointer, and its next renderer crashes in OSMesaGetCurrentContext. The next call
  // binds the context again.
  void release();

  // Culling is on by default; off draws every part (tests compare the two).
  void setCulling(bool on) { culling_ = on; }
  // Parts of the scene drawn by the last render, of partCount() loaded.
  std::size_t partsDrawn() const { return parts_drawn_; }
  std::size_t partCount() const { return mesh_.parts.size(); }

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  void makeCurrent();
  void drawParts(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera,
                 const Eigen::Matrix4d& clip_from_world);

  int width_px_;
  int height_px_;
  void* context_ = nullptr;           // OSMesaContext, kept opaque so users need no GL headers
  std::vector<std::uint8_t> buffer_;  // where OSMesa writes the image
  const void* bound_ = nullptr;       // the storage the context was last bound to
  unsigned vbo_ = 0;                  // the scene's positions, then its colours
  unsigned stream_ = 0;  // the same layout, refilled per frame with the culled runs' vertices
  SceneMesh mesh_;       // kept: culled runs are rebuilt from it
  bool culling_ = true;
  std::size_t parts_drawn_ = 0;
  // Per-frame scratch, kept to avoid allocations.
  std::vector<OccluderFace> faces_;
  std::vector<std::uint8_t> visible_;
  std::vector<float> stream_xyz_;
  std::vector<std::uint8_t> stream_rgba_;
  std::vector<RunDraw> draws_;
};

}  // namespace ab
