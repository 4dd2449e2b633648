// Ground truth of one rendered frame: which target blocks show, with how many pixels and where,
// read from the renderer's per-pixel block ids (so blocks hidden by shelves or outside the view
// have no pixels). Simulator side only: the robot never sees it.
#pragma once

#include <vector>

#include "sim/camera/camera_renderer.hpp"
#include "sim/score/detection_score.hpp"

namespace ab {

// One entry per block with at least one pixel, in block order.
std::vector<BlockView> visibleBlocks(const RenderedFrame& frame);

}  // namespace ab
