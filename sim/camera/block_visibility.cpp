// Per-block pixel counts and centroids from the id channel; see block_visibility.hpp.
#include "sim/camera/block_visibility.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

namespace ab {
namespace {
// The alpha (id) bytes of two RGBA pixels read as one little-endian 64-bit word.
constexpr std::uint64_t kIdBytes = 0xFF000000FF000000ull;
static_assert(std::endian::native == std::endian::little);
}  // namespace

std::vector<BlockView> visibleBlocks(const RenderedFrame& frame) {
  struct Sum {
    long n = 0;
    double u = 0.0, v = 0.0;
  };
  std::array<Sum, 256> sums{};
  const std::size_t w = static_cast<std::size_t>(frame.width_px);
  const std::uint8_t* px = frame.rgba.data();
  for (int row = 0; row < frame.height_px; ++row) {
    for (std::size_t col = 0; col < w; ++col) {
      // Most pixels show no block: skip four at a time while their ids are zero (the sums
      // still add in raster order, so the result is the same).
      if (col + 3 < w) {
        std::uint64_t four[2];
        std::memcpy(four, px + 4 * (row * w + col), sizeof four);
        if (((four[0] | four[1]) & kIdBytes) == 0) {
          col += 3;
          continue;
        }
      }
      const std::uint8_t id = px[4 * (row * w + col) + 3];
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
