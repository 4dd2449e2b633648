// Per-block pixel counts and centroids from the id channel; see block_visibility.hpp.
#include "core/camera/block_visibility.hpp"

#include <array>

namespace ab {

std::vector<BlockView> visibleBlocks(const RenderedFrame& frame) {
  struct Sum {
    long n = 0;
    double u = 0.0, v = 0.0;
  };
  std::array<Sum, 256> sums{};
  const std::size_t w = static_cast<std::size_t>(frame.width_px);
  for (int row = 0; row < frame.height_px; ++row) {
    for (std::size_t col = 0; col < w; ++col) {
      const std::uint8_t id = frame.rgba[4 * (row * w + col) + 3];
      if (id == 0) continue;
      Sum& s = sums[id];
      ++s.n;
      s.u += static_cast<double>(col) + 0.5;  // pixel centres
      s.v += row + 0.5;
    }
  }
  std::vector<BlockView> out;
  for (int id = 1; id < 256; ++id) {
    const Sum& s = sums[static_cast<std::size_t>(id)];
    if (s.n > 0) out.push_back({id - 1, static_cast<int>(s.n), s.u / s.n, s.v / s.n});
  }
  return out;
}

}  // namespace ab
