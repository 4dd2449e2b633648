"""Webots' Python controller API (R2023: `from controller import Robot, Motor, ...`) for
aislebench episodes: a thin ctypes layer over libController, which speaks the episode's lockstep
channel. wb.py says how the library is found (AISLEBENCH_WEBOTS_LIBRARY first)."""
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
