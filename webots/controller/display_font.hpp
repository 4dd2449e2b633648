// aislebench's own 5 x 7 bitmap font for wb_display_draw_text: digits, capital letters (small
// letters are drawn as capitals) and common punctuation; any other character is drawn as '?'.
// Each glyph is seven rows, top first, of five bits (bit 4 is the leftmost column).
#pragma once

#include <array>
#include <cstdint>

namespace abwb {

constexpr int glyph_width = 5, glyph_height = 7, glyph_advance = 6;

using Glyph = std::array<uint8_t, glyph_height>;

// The glyph for `c` (see above).
const Glyph& glyph_of(char c);

}  // namespace abwb
