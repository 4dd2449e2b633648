// One picture of an episode replay at simulated time t: the store plan, the robot's map as it
// was then, the route or plans, the lidar sweep, the true and believed paths so far, the robot,
// the true blocks (grey once in the basket), the blocks the camera has mapped, and a header with
// time, grasp state, arm, basket count and collisions; with the head-camera frames kept
// (TraceOptions), the robot's newest camera frame as an inset. `aislebench replay` encodes these
// as a video; the HTML report draws the same layers in the browser.
#pragma once

#include <opencv2/core.hpp>

#include "sim/episode/episode.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab::cli {

struct ReplayInput {
  const Scenario& scenario;
  const EpisodeRow& row;
  std::vector<Block> blocks;
  const EpisodeTrace& trace;
};

// The frame index of trace.replay.frames shown at time t_s (the last one at or before it).
std::size_t replayFrameAt(const EpisodeTrace& trace, double t_s);

// BGR picture of frame `index`; its width and height are even (video encoders need that).
cv::Mat drawReplayFrame(const ReplayInput& in, std::size_t index);

}  // namespace ab::cli
