"""Webots' Supervisor, refused: a robot's software may not read the simulator's truth, so
Supervisor() ends the episode with that message."""
from .robot import Robot
from .wb import lib


class Supervisor(Robot):
    def __init__(self):
        lib.abwb_supervisor_refuse()
