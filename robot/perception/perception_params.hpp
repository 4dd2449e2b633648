// The built-in stack's vision settings (perception.*; part of StackSettings): which blob
// detector, its thresholds, and how sightings become a map of block positions.
#pragma once

#include <string>

#include "robot/api/component_params.hpp"

namespace ab {

struct PerceptionParams {
  // The registered detector (robot/api/block_detector.hpp) and its own parameters
  // (perception.params). rgb_box: the reference project's RGB box R,G in [210,255], B in
  // [0,30]. hsv: hue/saturation/value thresholds with a morphological closing; robust to
  // exposure changes and rejects near-yellow distractors.
  std::string detector = "rgb_box";
  ComponentParams params;
  int min_blob_px = 6;          // the seed: "more than 5 pixels"
  double fuse_radius_m = 0.15;  // sightings closer than this to a mapped block update it
  double block_size_m = 0.07;   // edge of the target cubes: centre = board top + size / 2
  double max_range_m = 3.0;     // farther sightings are not mapped: beyond ~3 m a blob spans a
                                // few pixels and lands on the wrong board (false map entries)
};

}  // namespace ab
