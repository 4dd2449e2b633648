// The store as coloured triangles for the renderer: floor, walls, open-fronted shelf units with
// their boards, tables, distractor items and the yellow target blocks. Lighting is baked into
// the vertex colours here (one fixed directional light plus ambient), so the GL side only draws
// flat-coloured triangles and every face has one exact colour.
#pragma once

#include <cstdint>
#include <vector>

#include "core/scenario/world.hpp"

namespace ab {

// Alpha of a vertex: 0 for scenery, k + 1 for target block k (so the renderer's alpha channel is
// a per-pixel block id, the ground truth of which block a pixel shows).
inline constexpr int kMaxRenderedBlocks = 255;

struct SceneMesh {
  std::vector<float> xyz;          // 3 per vertex, world frame, metres
  std::vector<std::uint8_t> rgba;  // 4 per vertex
  std::size_t vertices() const { return xyz.size() / 3; }
};

// Blocks are the scenario's (or the episode's re-laid) targets; at most kMaxRenderedBlocks.
// Throws std::invalid_argument for more.
SceneMesh buildStoreMesh(const World& world, const std::vector<Block>& blocks);

// The target blocks' colour: emissive yellow (1, 1, 0), not shaded (facts.md).
inline constexpr std::uint8_t kBlockRgb[3] = {255, 255, 0};

}  // namespace ab
