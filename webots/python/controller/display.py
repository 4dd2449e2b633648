"""Webots' Display: drawing into the display's image, which the episode saves. Coordinates are
truncated to int as Webots' Python does; drawText uses aislebench's own 5 x 7 font."""
import ctypes

from .device import Device
from .wb import lib


def _ints(values):
    return (ctypes.c_int * len(values))(*[int(v) for v in values])


class Display(Device):
    RGB = 3
    RGBA = 4
    ARGB = 5
    BGRA = 6
    ABGR = 7

    def getWidth(self) -> int:
        return lib.wb_display_get_width(self._tag)

    def getHeight(self) -> int:
        return lib.wb_display_get_height(self._tag)

    def setColor(self, color: int):
        lib.wb_display_set_color(self._tag, int(color))

    def setAlpha(self, alpha: float):
        lib.wb_display_set_alpha(self._tag, float(alpha))

    def setOpacity(self, opacity: float):
        lib.wb_display_set_opacity(self._tag, float(opacity))

    def drawPixel(self, x, y):
        lib.wb_display_draw_pixel(self._tag, int(x), int(y))

    def drawLine(self, x1, y1, x2, y2):
        lib.wb_display_draw_line(self._tag, int(x1), int(y1), int(x2), int(y2))

    def drawRectangle(self, x, y, width, height):
        lib.wb_display_draw_rectangle(self._tag, int(x), int(y), int(width), int(height))

    def drawOval(self, cx, cy, a, b):
        lib.wb_display_draw_oval(self._tag, int(cx), int(cy), int(a), int(b))

    def drawPolygon(self, x, y):
        size = min(len(x), len(y))
        lib.wb_display_draw_polygon(self._tag, _ints(x[:size]), _ints(y[:size]), size)

    def drawText(self, text: str, x, y):
        lib.wb_display_draw_text(self._tag, str(text).encode(), int(x), int(y))

    def fillRectangle(self, x, y, width, height):
        lib.wb_display_fill_rectangle(self._tag, int(x), int(y), int(width), int(height))

    def fillOval(self, cx, cy, a, b):
        lib.wb_display_fill_oval(self._tag, int(cx), int(cy), int(a), int(b))

    def fillPolygon(self, x, y):
        size = min(len(x), len(y))
        lib.wb_display_fill_polygon(self._tag, _ints(x[:size]), _ints(y[:size]), size)
