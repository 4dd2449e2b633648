"""Webots' PositionSensor: a joint's encoder (rad or m, accumulating; NaN before the first
sample)."""
from .device import Device
from .wb import lib


class PositionSensor(Device):
    ROTATIONAL = 0
    ANGULAR = 0
    LINEAR = 1

    def enable(self, samplingPeriod: int):
        lib.wb_position_sensor_enable(self._tag, int(samplingPeriod))

    def disable(self):
        lib.wb_position_sensor_disable(self._tag)

    def getSamplingPeriod(self) -> int:
        return lib.wb_position_sensor_get_sampling_period(self._tag)

    def getValue(self) -> float:
        return lib.wb_position_sensor_get_value(self._tag)

    def getType(self) -> int:
        return lib.wb_position_sensor_get_type(self._tag)

    def getMotor(self):
        from .robot import Robot
        motor = lib.wb_position_sensor_get_motor(self._tag)
        return Robot._device(motor) if motor else None

    @property
    def value(self) -> float:
        return self.getValue()
