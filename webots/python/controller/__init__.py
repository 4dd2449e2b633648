"""Webots' Python controller API (R2023: `from controller import Robot, Motor, ...`) for
aislebench episodes: a thin ctypes layer over libController, which speaks the episode's lockstep
channel. wb.py says how the library is found (AISLEBENCH_WEBOTS_LIBRARY first).
The controller's stdout and stderr become line-buffered, as on Webots' console: a controller the
library ends (an unknown device, Supervisor) exits from C, and its last lines must still reach
the episode's log."""
import sys as _sys

for _stream in (_sys.stdout, _sys.stderr):
    try:
        _stream.reconfigure(line_buffering=True)
    except (AttributeError, ValueError):
        pass
from .camera import Camera, CameraRecognitionObject
from .device import Device
from .display import Display
from .lidar import Lidar, LidarPoint
from .motor import Motor
from .node import Node
from .position_sensor import PositionSensor
from .robot import Robot
from .sensors import GPS, Compass, Keyboard
from .supervisor import Supervisor

__all__ = ['Camera', 'CameraRecognitionObject', 'Compass', 'Device', 'Display', 'GPS', 'Keyboard',
           'Lidar', 'LidarPoint', 'Motor', 'Node', 'PositionSensor', 'Robot', 'Supervisor']
