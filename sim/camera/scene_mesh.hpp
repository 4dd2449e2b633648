// The store as coloured triangles for the renderer: floor, walls, open-fronted shelf units with
// their boards, tables, distractor items and the yellow target blocks. Lighting is baked into
// the vertex colours here (one fixed directional light plus ambient), so the GL side only draws
// flat-coloured triangles and every face has one exact colour. Each solid is also recorded as a
// part with its bounds, so the renderer can skip solids that cannot show.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/scenario/world.hpp"

namespace ab {

// Alpha of a vertex: 0 for scenery, k + 1 for target block k (so the renderer's alpha channel is
// a per-pixel block id, the ground truth of which block a pixel shows).
inline constexpr int kMaxRenderedBlocks = 255;

// One closed solid of the mesh (a box) or the floor quad: a range of vertices, in drawing order.
struct MeshPart {
  std::size_t first_vertex = 0;
  std::size_t vertex_count = 0;
  Eigen::AlignedBox3d bounds_m;  // of its vertices as stored (floats), world frame
  // Large opaque boxes (shelf back panels, walls) that can hide whole parts standing behind
  // them; for those, the box itself: centre, half extents along its own axes, yaw about z.
  bool occluder = false;
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

struct SceneMesh {
  std::vector<float> xyz;          // 3 per vertex, world frame, metres
  std::vector<std::uint8_t> rgba;  // 4 per vertex
  std::vector<MeshPart> parts;     // every vertex belongs to exactly one part, in order
  std::size_t vertices() const { return xyz.size() / 3; }
};

// Blocks are the scenario's (or the episode's re-laid) targets; at most kMaxRenderedBlocks.
// Throws std::invalid_argument for more.
SceneMesh buildStoreMesh(const World& world, const std::vector<Block>& blocks);

// The target blocks' colour: emissive yellow (1, 1, 0), not shaded (the reference world's blocks).
inline constexpr std::uint8_t kBlockRgb[3] = {255, 255, 0};

}  // namespace ab
