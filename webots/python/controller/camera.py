"""Webots' Camera and CameraRecognitionObject: getImage returns the BGRA bytes (None before the
first sample), getImageArray a list [width][height][3] of RGB values; the Recognition node's
objects are read from the simulator by the episode, as Webots' Recognition does."""
import ctypes

from .device import Device
from .wb import lib


class _RecognitionObject(ctypes.Structure):
    _fields_ = [('id', ctypes.c_int), ('position', ctypes.c_double * 3),
                ('orientation', ctypes.c_double * 4), ('size', ctypes.c_double * 2),
                ('position_on_image', ctypes.c_int * 2), ('size_on_image', ctypes.c_int * 2),
                ('number_of_colors', ctypes.c_int), ('colors', ctypes.POINTER(ctypes.c_double)),
                ('model', ctypes.c_char_p)]


class CameraRecognitionObject:
    def __init__(self, raw: _RecognitionObject):
        self.id = raw.id
        self.position = list(raw.position)
        self.orientation = list(raw.orientation)
        self.size = list(raw.size)
        self.position_on_image = list(raw.position_on_image)
        self.size_on_image = list(raw.size_on_image)
        self.number_of_colors = raw.number_of_colors
        self.colors = raw.colors[:3 * raw.number_of_colors] if raw.number_of_colors else []
        self.model = (raw.model or b'').decode()

    def getId(self) -> int:
        return self.id

    def getPosition(self):
        return self.position

    def getOrientation(self):
        return self.orientation

    def getSize(self):
        return self.size

    def getPositionOnImage(self):
        return self.position_on_image

    def getSizeOnImage(self):
        return self.size_on_image

    def getNumberOfColors(self) -> int:
        return self.number_of_colors

    def getColors(self):
        return self.colors

    def getModel(self) -> str:
        return self.model


class Camera(Device):
    def enable(self, samplingPeriod: int):
        lib.wb_camera_enable(self._tag, int(samplingPeriod))

    def disable(self):
        lib.wb_camera_disable(self._tag)

    def getSamplingPeriod(self) -> int:
        return lib.wb_camera_get_sampling_period(self._tag)

    def getWidth(self) -> int:
        return lib.wb_camera_get_width(self._tag)

    def getHeight(self) -> int:
        return lib.wb_camera_get_height(self._tag)

    def getFov(self) -> float:
        return lib.wb_camera_get_fov(self._tag)

    def getImage(self):
        address = lib.wb_camera_get_image(self._tag)
        if not address:
            return None
        return ctypes.string_at(address, 4 * self.getWidth() * self.getHeight())

    def getImageArray(self):
        image = self.getImage()
        if image is None:
            return None
        width, height = self.getWidth(), self.getHeight()
        return [[[image[4 * (y * width + x) + 2], image[4 * (y * width + x) + 1],
                  image[4 * (y * width + x)]] for y in range(height)] for x in range(width)]

    @staticmethod
    def imageGetRed(image, width: int, x: int, y: int) -> int:
        return image[4 * (y * width + x) + 2]

    @staticmethod
    def imageGetGreen(image, width: int, x: int, y: int) -> int:
        return image[4 * (y * width + x) + 1]

    @staticmethod
    def imageGetBlue(image, width: int, x: int, y: int) -> int:
        return image[4 * (y * width + x)]

    @staticmethod
    def imageGetGray(image, width: int, x: int, y: int) -> int:
        p = 4 * (y * width + x)
        return (image[p] + image[p + 1] + image[p + 2]) // 3

    imageGetGrey = imageGetGray

    def hasRecognition(self) -> bool:
        return lib.wb_camera_has_recognition(self._tag)

    def recognitionEnable(self, samplingPeriod: int):
        lib.wb_camera_recognition_enable(self._tag, int(samplingPeriod))

    def recognitionDisable(self):
        lib.wb_camera_recognition_disable(self._tag)

    def recognitionGetSamplingPeriod(self) -> int:
        return lib.wb_camera_recognition_get_sampling_period(self._tag)

    getRecognitionSamplingPeriod = recognitionGetSamplingPeriod

    def getRecognitionNumberOfObjects(self) -> int:
        return lib.wb_camera_recognition_get_number_of_objects(self._tag)

    def getRecognitionObjects(self):
        count = self.getRecognitionNumberOfObjects()
        address = lib.wb_camera_recognition_get_objects(self._tag)
        if not address or count == 0:
            return []
        raw = ctypes.cast(address, ctypes.POINTER(_RecognitionObject))
        return [CameraRecognitionObject(raw[k]) for k in range(count)]
