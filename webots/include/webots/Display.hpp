// Webots' C++ controller API for aislebench: webots::Display (drawing into the display's image,
// which the episode saves; text in aislebench's 5 x 7 font).
#pragma once

#include <webots/display.h>

#include <string>
#include <webots/Device.hpp>

namespace webots {

class Display : public Device {
 public:
  explicit Display(const std::string &name) : Device(name) {}
  explicit Display(WbDeviceTag tag) : Device(tag) {}

  int getWidth() const { return wb_display_get_width(getTag()); }
  int getHeight() const { return wb_display_get_height(getTag()); }
  virtual void setColor(int color) { wb_display_set_color(getTag(), color); }
  virtual void setAlpha(double alpha) { wb_display_set_alpha(getTag(), alpha); }
  virtual void setOpacity(double opacity) { wb_display_set_opacity(getTag(), opacity); }
  virtual void drawPixel(int x, int y) { wb_display_draw_pixel(getTag(), x, y); }
  virtual void drawLine(int x1, int y1, int x2, int y2) {
    wb_display_draw_line(getTag(), x1, y1, x2, y2);
  }
  virtual void drawRectangle(int x, int y, int width, int height) {
    wb_display_draw_rectangle(getTag(), x, y, width, height);
  }
  virtual void drawOval(int cx, int cy, int a, int b) {
    wb_display_draw_oval(getTag(), cx, cy, a, b);
  }
  virtual void drawPolygon(const int *x, const int *y, int size) {
    wb_display_draw_polygon(getTag(), x, y, size);
  }
  virtual void drawText(const std::string &text, int x, int y) {
    wb_display_draw_text(getTag(), text.c_str(), x, y);
  }
  virtual void fillRectangle(int x, int y, int width, int height) {
    wb_display_fill_rectangle(getTag(), x, y, width, height);
  }
  virtual void fillOval(int cx, int cy, int a, int b) {
    wb_display_fill_oval(getTag(), cx, cy, a, b);
  }
  virtual void fillPolygon(const int *x, const int *y, int size) {
    wb_display_fill_polygon(getTag(), x, y, size);
  }
};

}  // namespace webots
