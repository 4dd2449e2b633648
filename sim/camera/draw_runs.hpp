// How the renderer draws a culled scene so that every pixel stays as when drawing it all.
// Mesa's draw module (llvmpipe's vertex stage) cuts a draw into runs of kDrawRunVertices and
// sends a whole run through its clipping pipeline as soon as one vertex of the run lies outside
// the view volume; that pipeline has its own back-face test (in float, before llvmpipe's in fixed
// point), and the two disagree on a few triangles seen edge-on. Skipping parts changes which run
// a triangle is in, so the culled scene is drawn run by run of the full mesh: each run's kept
// vertices, plus, when a skipped vertex of the run lay outside the view volume, a zero-area
// triangle on such a vertex, so every run takes the path it takes when everything is drawn.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/camera/scene_mesh.hpp"

namespace ab {

// Mesa 22's draw module runs at most 4096 vertices at a time; for triangles, 4095.
inline constexpr std::size_t kDrawRunVertices = 4095;

// One draw call: `count` vertices from `first`, either of the mesh as uploaded (whole runs) or of
// the frame's vertex stream.
struct RunDraw {
  bool from_mesh = false;
  std::size_t first = 0;
  std::size_t count = 0;
};

// Where a point lies for GL's clipping, decided with a tolerance far above float rounding.
enum class ClipSide { kInside, kOutside, kUnsure };
ClipSide clipSide(const Eigen::Vector4d& clip);

// The draws for the mesh's parts with visible[i] != 0. `clip_from_world` is the projection times
// the view. Vertices that do not come from the mesh as is are appended to stream_xyz and
// stream_rgba (cleared first), in the mesh's layout.
void buildRunDraws(const SceneMesh& mesh, const std::vector<std::uint8_t>& visible,
                   const Eigen::Matrix4d& clip_from_world, std::vector<float>& stream_xyz,
                   std::vector<std::uint8_t>& stream_rgba, std::vector<RunDraw>& draws);

}  // namespace ab
