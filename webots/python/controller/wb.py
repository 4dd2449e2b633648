"""The ctypes handle on libController (Webots' C API as aislebench implements it), which every
class of the package calls. The library is found as follows, first match wins:
  1. the environment variable AISLEBENCH_WEBOTS_LIBRARY (its absolute path; the episode sets it);
  2. <package>/../../lib/libController.so (the build tree: build/webots/python/controller and
     build/webots/lib);
  3. <package>/../../../libController.so (an install: PREFIX/lib/aislebench/python/controller
     and PREFIX/lib)."""
import ctypes
import os
import pathlib


def _library_path() -> str:
    configured = os.environ.get('AISLEBENCH_WEBOTS_LIBRARY')
    if configured:
        return configured
    here = pathlib.Path(__file__).resolve().parent
    for candidate in (here.parent.parent / 'lib' / 'libController.so',
                      here.parent.parent.parent / 'libController.so'):
        if candidate.exists():
            return str(candidate)
    raise ImportError('libController.so not found: set AISLEBENCH_WEBOTS_LIBRARY')


lib = ctypes.cdll.LoadLibrary(_library_path())

tag = ctypes.c_ushort
_d, _i, _b, _s = ctypes.c_double, ctypes.c_int, ctypes.c_bool, ctypes.c_char_p
_pd = ctypes.POINTER(ctypes.c_double)
_pf = ctypes.POINTER(ctypes.c_float)
_pu8 = ctypes.POINTER(ctypes.c_ubyte)
_pi = ctypes.POINTER(ctypes.c_int)


def _declare(name, restype, *argtypes):
    function = getattr(lib, name)
    function.restype = restype
    function.argtypes = list(argtypes)


for _name, _res, _args in [
        ('wb_robot_init', None, ()), ('wb_robot_cleanup', None, ()),
        ('wb_robot_step', _i, (_i,)), ('wb_robot_get_time', _d, ()),
        ('wb_robot_get_basic_time_step', _d, ()), ('wb_robot_get_name', _s, ()),
        ('wb_robot_get_model', _s, ()), ('wb_robot_get_custom_data', _s, ()),
        ('wb_robot_set_custom_data', None, (_s,)), ('wb_robot_get_device', tag, (_s,)),
        ('wb_robot_get_number_of_devices', _i, ()),
        ('wb_robot_get_device_by_index', tag, (_i,)),
        ('wb_device_get_name', _s, (tag,)), ('wb_device_get_node_type', _i, (tag,)),
        ('abwb_supervisor_refuse', None, ()),
        ('wb_motor_set_position', None, (tag, _d)), ('wb_motor_set_velocity', None, (tag, _d)),
        ('wb_motor_set_acceleration', None, (tag, _d)),
        ('wb_motor_get_target_position', _d, (tag,)), ('wb_motor_get_min_position', _d, (tag,)),
        ('wb_motor_get_max_position', _d, (tag,)), ('wb_motor_get_velocity', _d, (tag,)),
        ('wb_motor_get_max_velocity', _d, (tag,)), ('wb_motor_get_acceleration', _d, (tag,)),
        ('wb_motor_get_available_force', _d, (tag,)), ('wb_motor_get_max_force', _d, (tag,)),
        ('wb_motor_get_available_torque', _d, (tag,)), ('wb_motor_get_max_torque', _d, (tag,)),
        ('wb_motor_get_type', _i, (tag,)), ('wb_motor_get_position_sensor', tag, (tag,)),
        ('wb_position_sensor_enable', None, (tag, _i)),
        ('wb_position_sensor_disable', None, (tag,)),
        ('wb_position_sensor_get_sampling_period', _i, (tag,)),
        ('wb_position_sensor_get_value', _d, (tag,)), ('wb_position_sensor_get_type', _i, (tag,)),
        ('wb_position_sensor_get_motor', tag, (tag,)),
        ('wb_lidar_enable', None, (tag, _i)), ('wb_lidar_disable', None, (tag,)),
        ('wb_lidar_get_sampling_period', _i, (tag,)),
        ('wb_lidar_enable_point_cloud', None, (tag,)),
        ('wb_lidar_disable_point_cloud', None, (tag,)),
        ('wb_lidar_is_point_cloud_enabled', _b, (tag,)),
        ('wb_lidar_get_range_image', _pf, (tag,)),
        ('wb_lidar_get_layer_range_image', _pf, (tag, _i)),
        ('wb_lidar_get_point_cloud', ctypes.c_void_p, (tag,)),
        ('wb_lidar_get_layer_point_cloud', ctypes.c_void_p, (tag, _i)),
        ('wb_lidar_get_number_of_points', _i, (tag,)),
        ('wb_lidar_get_horizontal_resolution', _i, (tag,)),
        ('wb_lidar_get_number_of_layers', _i, (tag,)), ('wb_lidar_get_fov', _d, (tag,)),
        ('wb_lidar_get_vertical_fov', _d, (tag,)), ('wb_lidar_get_min_range', _d, (tag,)),
        ('wb_lidar_get_max_range', _d, (tag,)), ('wb_lidar_get_frequency', _d, (tag,)),
        ('wb_lidar_get_min_frequency', _d, (tag,)), ('wb_lidar_get_max_frequency', _d, (tag,)),
        ('wb_camera_enable', None, (tag, _i)), ('wb_camera_disable', None, (tag,)),
        ('wb_camera_get_sampling_period', _i, (tag,)),
        ('wb_camera_get_image', ctypes.c_void_p, (tag,)), ('wb_camera_get_width', _i, (tag,)),
        ('wb_camera_get_height', _i, (tag,)), ('wb_camera_get_fov', _d, (tag,)),
        ('wb_camera_has_recognition', _b, (tag,)),
        ('wb_camera_recognition_enable', None, (tag, _i)),
        ('wb_camera_recognition_disable', None, (tag,)),
        ('wb_camera_recognition_get_sampling_period', _i, (tag,)),
        ('wb_camera_recognition_get_number_of_objects', _i, (tag,)),
        ('wb_camera_recognition_get_objects', ctypes.c_void_p, (tag,)),
        ('wb_compass_enable', None, (tag, _i)), ('wb_compass_disable', None, (tag,)),
        ('wb_compass_get_sampling_period', _i, (tag,)), ('wb_compass_get_values', _pd, (tag,)),
        ('wb_gps_enable', None, (tag, _i)), ('wb_gps_disable', None, (tag,)),
        ('wb_gps_get_sampling_period', _i, (tag,)), ('wb_gps_get_values', _pd, (tag,)),
        ('wb_gps_get_speed', _d, (tag,)), ('wb_gps_get_speed_vector', _pd, (tag,)),
        ('wb_gps_get_coordinate_system', _i, (tag,)),
        ('wb_keyboard_enable', None, (_i,)), ('wb_keyboard_disable', None, ()),
        ('wb_keyboard_get_sampling_period', _i, ()), ('wb_keyboard_get_key', _i, ()),
        ('wb_display_get_width', _i, (tag,)), ('wb_display_get_height', _i, (tag,)),
        ('wb_display_set_color', None, (tag, _i)), ('wb_display_set_alpha', None, (tag, _d)),
        ('wb_display_set_opacity', None, (tag, _d)),
        ('wb_display_draw_pixel', None, (tag, _i, _i)),
        ('wb_display_draw_line', None, (tag, _i, _i, _i, _i)),
        ('wb_display_draw_rectangle', None, (tag, _i, _i, _i, _i)),
        ('wb_display_draw_oval', None, (tag, _i, _i, _i, _i)),
        ('wb_display_draw_polygon', None, (tag, _pi, _pi, _i)),
        ('wb_display_draw_text', None, (tag, _s, _i, _i)),
        ('wb_display_fill_rectangle', None, (tag, _i, _i, _i, _i)),
        ('wb_display_fill_oval', None, (tag, _i, _i, _i, _i)),
        ('wb_display_fill_polygon', None, (tag, _pi, _pi, _i))]:
    _declare(_name, _res, *_args)
