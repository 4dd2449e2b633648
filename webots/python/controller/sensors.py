"""Webots' Compass (north vector in the device's frame), GPS (world metres, m/s) and Keyboard
(batch episodes have none: getKey is always -1). Values are NaN before the first sample."""
from .device import Device
from .wb import lib


class Compass(Device):
    def enable(self, samplingPeriod: int):
        lib.wb_compass_enable(self._tag, int(samplingPeriod))

    def disable(self):
        lib.wb_compass_disable(self._tag)

    def getSamplingPeriod(self) -> int:
        return lib.wb_compass_get_sampling_period(self._tag)

    def getValues(self):
        return lib.wb_compass_get_values(self._tag)[:3]


class GPS(Device):
    LOCAL = 0
    WGS84 = 1

    def enable(self, samplingPeriod: int):
        lib.wb_gps_enable(self._tag, int(samplingPeriod))

    def disable(self):
        lib.wb_gps_disable(self._tag)

    def getSamplingPeriod(self) -> int:
        return lib.wb_gps_get_sampling_period(self._tag)

    def getValues(self):
        return lib.wb_gps_get_values(self._tag)[:3]

    def getSpeed(self) -> float:
        return lib.wb_gps_get_speed(self._tag)

    def getSpeedVector(self):
        return lib.wb_gps_get_speed_vector(self._tag)[:3]

    def getCoordinateSystem(self) -> int:
        return lib.wb_gps_get_coordinate_system(self._tag)


class Keyboard:
    END = 312
    HOME = 313
    LEFT = 314
    UP = 315
    RIGHT = 316
    DOWN = 317
    PAGEUP = 366
    PAGEDOWN = 367
    NUMPAD_HOME = 375
    NUMPAD_LEFT = 376
    NUMPAD_UP = 377
    NUMPAD_RIGHT = 378
    NUMPAD_DOWN = 379
    NUMPAD_END = 382
    KEY = 0x0000ffff
    SHIFT = 0x00010000
    CONTROL = 0x00020000
    ALT = 0x00040000

    def enable(self, samplingPeriod: int):
        lib.wb_keyboard_enable(int(samplingPeriod))

    def disable(self):
        lib.wb_keyboard_disable()

    def getSamplingPeriod(self) -> int:
        return lib.wb_keyboard_get_sampling_period()

    def getKey(self) -> int:
        return lib.wb_keyboard_get_key()
