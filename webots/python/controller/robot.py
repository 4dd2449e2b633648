"""Webots' Robot: one per controller process (a second Robot() prints Webots' error and does
nothing), step(ms) returning -1 once the episode is over, and devices by name as the right
class."""
import sys

from .camera import Camera
from .device import Device
from .display import Display
from .lidar import Lidar
from .motor import Motor
from .node import Node
from .position_sensor import PositionSensor
from .sensors import GPS, Compass, Keyboard
from .wb import lib

_CLASSES = {Node.ROTATIONAL_MOTOR: Motor, Node.LINEAR_MOTOR: Motor,
            Node.POSITION_SENSOR: PositionSensor, Node.LIDAR: Lidar, Node.CAMERA: Camera,
            Node.COMPASS: Compass, Node.GPS: GPS, Node.DISPLAY: Display}


class Robot:
    created = None
    _devices = {}

    def __init__(self):
        if Robot.created is not None:
            print('Error: only one Robot instance can be created per controller process.',
                  file=sys.stderr)
            return
        Robot.created = self
        lib.wb_robot_init()
        self.keyboard = Keyboard()

    def step(self, duration: int = None) -> int:
        if duration is None:
            duration = int(self.getBasicTimeStep())
        return lib.wb_robot_step(int(duration))

    def getTime(self) -> float:
        return lib.wb_robot_get_time()

    def getBasicTimeStep(self) -> float:
        return lib.wb_robot_get_basic_time_step()

    def getName(self) -> str:
        return lib.wb_robot_get_name().decode()

    def getModel(self) -> str:
        return lib.wb_robot_get_model().decode()

    def getCustomData(self) -> str:
        return lib.wb_robot_get_custom_data().decode()

    def setCustomData(self, data: str):
        lib.wb_robot_set_custom_data(str(data).encode())

    def getSupervisor(self) -> bool:
        return False

    def getKeyboard(self) -> Keyboard:
        return Keyboard()

    @classmethod
    def _device(cls, tag):
        """The one object of the device behind `tag` (getDevice and getPositionSensor share it)."""
        if tag not in Robot._devices:
            kind = _CLASSES.get(lib.wb_device_get_node_type(tag), Device)
            Robot._devices[tag] = kind(tag)
        return Robot._devices[tag]

    def getDevice(self, name: str):
        return self._device(lib.wb_robot_get_device(name.encode()))

    def getDeviceByIndex(self, index: int):
        tag = lib.wb_robot_get_device_by_index(int(index))
        return self._device(tag) if tag else None

    def getNumberOfDevices(self) -> int:
        return lib.wb_robot_get_number_of_devices()

    # Older Webots names of getDevice.
    getMotor = getPositionSensor = getLidar = getCamera = getCompass = getGPS = getDevice
    getDisplay = getDevice
