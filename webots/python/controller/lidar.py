"""Webots' Lidar and LidarPoint: the range image as a list of floats (left to right, first layer
to last, inf for no return; None before the first sample) and the point cloud in the lidar's
frame (x forward, y left, z up)."""
import ctypes

from .device import Device
from .wb import lib


class LidarPoint(ctypes.Structure):
    _fields_ = [('x', ctypes.c_float), ('y', ctypes.c_float), ('z', ctypes.c_float),
                ('layer_id', ctypes.c_int), ('time', ctypes.c_float)]

    def __repr__(self):
        return f'LidarPoint(x={self.x}, y={self.y}, z={self.z}, layer_id={self.layer_id})'


class Lidar(Device):
    def enable(self, samplingPeriod: int):
        lib.wb_lidar_enable(self._tag, int(samplingPeriod))

    def disable(self):
        lib.wb_lidar_disable(self._tag)

    def getSamplingPeriod(self) -> int:
        return lib.wb_lidar_get_sampling_period(self._tag)

    def enablePointCloud(self):
        lib.wb_lidar_enable_point_cloud(self._tag)

    def disablePointCloud(self):
        lib.wb_lidar_disable_point_cloud(self._tag)

    def isPointCloudEnabled(self) -> bool:
        return lib.wb_lidar_is_point_cloud_enabled(self._tag)

    @staticmethod
    def _floats(pointer, count, data_type):
        if not pointer:
            return None
        if data_type == 'buffer':
            return ctypes.string_at(pointer, count * 4)
        return pointer[:count]

    def getRangeImage(self, data_type='list'):
        return self._floats(lib.wb_lidar_get_range_image(self._tag), self.getNumberOfPoints(),
                            data_type)

    def getLayerRangeImage(self, layer: int, data_type='list'):
        return self._floats(lib.wb_lidar_get_layer_range_image(self._tag, int(layer)),
                            self.getHorizontalResolution(), data_type)

    @staticmethod
    def _points(address, count, data_type):
        if not address:
            return None
        raw = ctypes.string_at(address, count * ctypes.sizeof(LidarPoint))
        if data_type == 'buffer':
            return raw
        return list((LidarPoint * count).from_buffer_copy(raw))

    def getPointCloud(self, data_type='list'):
        return self._points(lib.wb_lidar_get_point_cloud(self._tag), self.getNumberOfPoints(),
                            data_type)

    def getLayerPointCloud(self, layer: int, data_type='list'):
        return self._points(lib.wb_lidar_get_layer_point_cloud(self._tag, int(layer)),
                            self.getHorizontalResolution(), data_type)

    def getNumberOfPoints(self) -> int:
        return lib.wb_lidar_get_number_of_points(self._tag)

    def getHorizontalResolution(self) -> int:
        return lib.wb_lidar_get_horizontal_resolution(self._tag)

    def getNumberOfLayers(self) -> int:
        return lib.wb_lidar_get_number_of_layers(self._tag)

    def getFov(self) -> float:
        return lib.wb_lidar_get_fov(self._tag)

    def getVerticalFov(self) -> float:
        return lib.wb_lidar_get_vertical_fov(self._tag)

    def getMinRange(self) -> float:
        return lib.wb_lidar_get_min_range(self._tag)

    def getMaxRange(self) -> float:
        return lib.wb_lidar_get_max_range(self._tag)

    def getFrequency(self) -> float:
        return lib.wb_lidar_get_frequency(self._tag)

    def getMinFrequency(self) -> float:
        return lib.wb_lidar_get_min_frequency(self._tag)

    def getMaxFrequency(self) -> float:
        return lib.wb_lidar_get_max_frequency(self._tag)
