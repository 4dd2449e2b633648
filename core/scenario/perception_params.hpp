// The robot's vision software (perception.*): which blob detector, its thresholds, and how
// sightings become a map of block positions.
#pragma once

namespace ab {

enum class DetectorKind { Seed, Hsv };

struct PerceptionParams {
  DetectorKind detector = DetectorKind::Seed;
  int min_blob_px = 6;              // the seed: "more than 5 pixels"
  double fuse_radius_m = 0.15;      // sightings closer than this to a mapped block update it
};

}  // namespace ab
