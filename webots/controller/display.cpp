// Webots' wb_display_* functions: drawing into the display's RGBA image in the channel (row
// major, origin top-left, clipped to the display), with the pen's colour, alpha and opacity:
// a drawn pixel becomes opacity * (colour, alpha) + (1 - opacity) * what was there. Text is
// drawn with aislebench's own 5 x 7 font (display_font.hpp), 6 pixels a character, its top-left
// corner at (x, y).
#include "webots/display.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "webots/controller/client.hpp"
#include "webots/controller/display_font.hpp"

namespace {

struct Canvas {
  const abwb_device* device;
  abwb::DeviceCache* pen;

  void plot(int x, int y) const {
    if (x < 0 || y < 0 || x >= device->width || y >= device->height) return;
    uint8_t* p =
        abwb::bulk_of(*device) +
        4u * (static_cast<size_t>(y) * static_cast<size_t>(device->width) + static_cast<size_t>(x));
    const double o = pen->pen_opacity;
    const double target[4] = {double(pen->pen_rgb[0]), double(pen->pen_rgb[1]),
                              double(pen->pen_rgb[2]), 255.0 * pen->pen_alpha};
    for (int k = 0; k < 4; ++k) {
      p[k] = static_cast<uint8_t>(std::lround(o * target[k] + (1.0 - o) * p[k]));
    }
  }

  void span(int x0, int x1, int y) const {
    if (y < 0 || y >= device->height) return;
    for (int x = std::max(x0, 0); x <= std::min(x1, device->width - 1); ++x) plot(x, y);
  }

  void line(int x0, int y0, int x1, int y1) const {
    const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
    const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    for (;;) {
      plot(x0, y0);
      if (x0 == x1 && y0 == y1) return;
      const int e2 = 2 * error;
      if (e2 >= dy) error += dy, x0 += sx;
      if (e2 <= dx) error += dx, y0 += sy;
    }
  }
};

bool canvas(WbDeviceTag tag, const char* function, Canvas& out) {
  const abwb_device* d = abwb::device_of(tag, ABWB_DISPLAY, function);
  if (d == nullptr) return false;
  out = Canvas{d, &abwb::cache_of(tag)};
  return true;
}

// Half-widths of an ellipse with semi-axes a, b at each row offset -b..b.
int half_width(int a, int b, int dy) {
  if (b == 0) return a;
  const double t = 1.0 - double(dy) * double(dy) / (double(b) * double(b));
  return static_cast<int>(std::lround(a * std::sqrt(std::max(t, 0.0))));
}

}  // namespace

extern "C" {

int wb_display_get_width(WbDeviceTag tag) {
  const abwb_device* d = abwb::device_of(tag, ABWB_DISPLAY, __func__);
  return d ? d->width : 0;
}

int wb_display_get_height(WbDeviceTag tag) {
  const abwb_device* d = abwb::device_of(tag, ABWB_DISPLAY, __func__);
  return d ? d->height : 0;
}

void wb_display_set_color(WbDeviceTag tag, int color) {
  Canvas c{};
  if (!canvas(tag, __func__, c)) return;
  c.pen->pen_rgb[0] = static_cast<uint8_t>((color >> 16) & 0xff);
  c.pen->pen_rgb[1] = static_cast<uint8_t>((color >> 8) & 0xff);
  c.pen->pen_rgb[2] = static_cast<uint8_t>(color & 0xff);
}

void wb_display_set_alpha(WbDeviceTag tag, double alpha) {
  Canvas c{};
  if (canvas(tag, __func__, c)) c.pen->pen_alpha = std::clamp(alpha, 0.0, 1.0);
}

void wb_display_set_opacity(WbDeviceTag tag, double opacity) {
  Canvas c{};
  if (canvas(tag, __func__, c)) c.pen->pen_opacity = std::clamp(opacity, 0.0, 1.0);
}

void wb_display_draw_pixel(WbDeviceTag tag, int x, int y) {
  Canvas c{};
  if (canvas(tag, __func__, c)) c.plot(x, y);
}

void wb_display_draw_line(WbDeviceTag tag, int x1, int y1, int x2, int y2) {
  Canvas c{};
  if (canvas(tag, __func__, c)) c.line(x1, y1, x2, y2);
}

void wb_display_draw_rectangle(WbDeviceTag tag, int x, int y, int width, int height) {
  Canvas c{};
  if (!canvas(tag, __func__, c) || width <= 0 || height <= 0) return;
  const int x1 = x + width - 1, y1 = y + height - 1;
  c.span(x, x1, y);
  c.span(x, x1, y1);
  for (int row = y + 1; row < y1; ++row) c.plot(x, row), c.plot(x1, row);
}

void wb_display_fill_rectangle(WbDeviceTag tag, int x, int y, int width, int height) {
  Canvas c{};
  if (!canvas(tag, __func__, c) || width <= 0 || height <= 0) return;
  for (int row = y; row < y + height; ++row) c.span(x, x + width - 1, row);
}

void wb_display_draw_oval(WbDeviceTag tag, int cx, int cy, int a, int b) {
  Canvas c{};
  if (!canvas(tag, __func__, c) || a < 0 || b < 0) return;
  // Joins the outline's points row by row so that flat parts leave no gaps.
  int previous = half_width(a, b, -b);
  for (int dy = -b; dy <= b; ++dy) {
    const int w = half_width(a, b, dy);
    const int from = std::min(w, previous), to = std::max(w, previous);
    c.span(cx - to, cx - from, cy + dy);
    c.span(cx + from, cx + to, cy + dy);
    previous = w;
  }
}

void wb_display_fill_oval(WbDeviceTag tag, int cx, int cy, int a, int b) {
  Canvas c{};
  if (!canvas(tag, __func__, c) || a < 0 || b < 0) return;
  for (int dy = -b; dy <= b; ++dy) {
    const int w = half_width(a, b, dy);
    c.span(cx - w, cx + w, cy + dy);
  }
}

void wb_display_draw_polygon(WbDeviceTag tag, const int* x, const int* y, int size) {
  Canvas c{};
  if (!canvas(tag, __func__, c) || x == nullptr || y == nullptr || size <= 0) return;
  for (int i = 0; i < size; ++i) {
    const int j = (i + 1) % size;
    c.line(x[i], y[i], x[j], y[j]);
  }
}

void wb_display_fill_polygon(WbDeviceTag tag, const int* x, const int* y, int size) {
  Canvas c{};
  if (!canvas(tag, __func__, c) || x == nullptr || y == nullptr || size < 3) return;
  const int top = *std::min_element(y, y + size), bottom = *std::max_element(y, y + size);
  std::vector<double> crossings;
  for (int row = top; row <= bottom; ++row) {
    // Even-odd rule at the row's centre line, vertices at their pixels' centres.
    const double yc = row + 0.5;
    crossings.clear();
    for (int i = 0; i < size; ++i) {
      const int j = (i + 1) % size;
      const double y0 = y[i] + 0.5, y1 = y[j] + 0.5;
      if ((y0 <= yc) != (y1 <= yc)) {
        crossings.push_back(x[i] + (yc - y0) * (x[j] - x[i]) / (y1 - y0));
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
      c.span(static_cast<int>(std::ceil(crossings[k])),
             static_cast<int>(std::floor(crossings[k + 1])), row);
    }
  }
  wb_display_draw_polygon(tag, x, y, size);
}

void wb_display_draw_text(WbDeviceTag tag, const char* text, int x, int y) {
  Canvas c{};
  if (!canvas(tag, __func__, c) || text == nullptr) return;
  for (int k = 0; text[k] != '\0'; ++k) {
    const abwb::Glyph& g = abwb::glyph_of(text[k]);
    const int left = x + k * abwb::glyph_advance;
    for (int row = 0; row < abwb::glyph_height; ++row) {
      for (int column = 0; column < abwb::glyph_width; ++column) {
        if (g[static_cast<size_t>(row)] & (0x10 >> column)) c.plot(left + column, y + row);
      }
    }
  }
}

}  // extern "C"
