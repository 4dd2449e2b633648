// One head-camera frame as the robot's software receives it: 8-bit RGB pixels, rows top to
// bottom, with the time it was taken. Pixel (col, row) covers [col, col+1) x [row, row+1) in
// image coordinates, so its centre is at (col + 0.5, row + 0.5).
#pragma once

#include <cstdint>
#include <vector>

namespace ab {

struct CameraImage {
  double t_s = 0.0;
  // The head joints the frame was taken with (as the robot's joint_states would report them).
  double head_pan_rad = 0.0;
  double head_tilt_rad = 0.0;
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  // width_px * height_px * 3 bytes, R G B per pixel, row-major

  std::uint8_t* pixel(int col, int row) {
    return rgb.data() + 3 * (static_cast<std::size_t>(row) * width_px + col);
  }
  const std::uint8_t* pixel(int col, int row) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(row) * width_px + col);
  }
};

}  // namespace ab
