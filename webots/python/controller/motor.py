"""Webots' Motor (rotational or linear): setPosition(float('inf')) then setVelocity is velocity
control; otherwise setVelocity is the speed limit of position control."""
from .device import Device
from .wb import lib


class Motor(Device):
    ROTATIONAL = 0
    LINEAR = 1

    def setPosition(self, position: float):
        lib.wb_motor_set_position(self._tag, float(position))

    def setVelocity(self, velocity: float):
        lib.wb_motor_set_velocity(self._tag, float(velocity))

    def setAcceleration(self, acceleration: float):
        lib.wb_motor_set_acceleration(self._tag, float(acceleration))

    def getTargetPosition(self) -> float:
        return lib.wb_motor_get_target_position(self._tag)

    def getMinPosition(self) -> float:
        return lib.wb_motor_get_min_position(self._tag)

    def getMaxPosition(self) -> float:
        return lib.wb_motor_get_max_position(self._tag)

    def getVelocity(self) -> float:
        return lib.wb_motor_get_velocity(self._tag)

    def getMaxVelocity(self) -> float:
        return lib.wb_motor_get_max_velocity(self._tag)

    def getAcceleration(self) -> float:
        return lib.wb_motor_get_acceleration(self._tag)

    def getAvailableForce(self) -> float:
        return lib.wb_motor_get_available_force(self._tag)

    def getMaxForce(self) -> float:
        return lib.wb_motor_get_max_force(self._tag)

    def getAvailableTorque(self) -> float:
        return lib.wb_motor_get_available_torque(self._tag)

    def getMaxTorque(self) -> float:
        return lib.wb_motor_get_max_torque(self._tag)

    def getType(self) -> int:
        return lib.wb_motor_get_type(self._tag)

    def getPositionSensor(self):
        from .robot import Robot
        sensor = lib.wb_motor_get_position_sensor(self._tag)
        return Robot._device(sensor) if sensor else None
