"""Webots' Device: a device of the robot by name (or tag), its name and node type."""
from .wb import lib


class Device:
    def __init__(self, name):
        if isinstance(name, int):
            self._tag = name
        else:
            self._tag = lib.wb_robot_get_device(name.encode())

    def getName(self) -> str:
        return lib.wb_device_get_name(self._tag).decode()

    def getNodeType(self) -> int:
        return lib.wb_device_get_node_type(self._tag)

    def getTag(self) -> int:
        return self._tag

    @property
    def name(self) -> str:
        return self.getName()

    @property
    def node_type(self) -> int:
        return self.getNodeType()
