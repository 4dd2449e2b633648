// The robot's vision software (perception.*): which blob detector, its thresholds, and how
// sightings become a map of block positions.
#pragma once

namespace ab {

// seed: the seed's RGB box R,G in [210,255], B in [0,30]. hsv: hue/saturation/value thresholds
// with a morphological closing; robust to exposure changes and rejects near-yellow distractors.
enum class DetectorKind { Seed, Hsv };

struct PerceptionParams {
  DetectorKind detector = DetectorKind::Seed;
  int min_blob_px = 6;          // the seed: "more than 5 pixels"
  double fuse_radius_m = 0.15;  // sightings closer than this to a mapped block update it
  double block_size_m = 0.07;   // edge of the target cubes: centre = board top + size / 2
  double max_range_m = 3.0;     // farther sightings are not mapped: beyond ~3 m a blob spans a
                                // few pixels and lands on the wrong board (false map entries)
};

}  // namespace ab
