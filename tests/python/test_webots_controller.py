"""The Python package `controller` (Webots' R2023 API over libController) against the test-only
fake episode (tests/webots/webots_fake_episode.*, run through the abwb_fake_episode tool): the step's
end, failures, motor commands, sensors, lidar, camera, display, custom data, Robot() twice.
The build tree comes from AISLEBENCH_TOOL (<build>/tool/aislebench) or the aislebench module."""
import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONTROLLER = ROOT / 'tests' / 'webots' / 'controllers' / 'py_controller.py'


def _build() -> pathlib.Path:
    tool = os.environ.get('AISLEBENCH_TOOL')
    if tool:
        return pathlib.Path(tool).resolve().parents[1]
    import _aislebench
    return pathlib.Path(_aislebench.__file__).resolve().parents[1]


def run(mode, steps=5, custom_data=None, library=None):
    build = _build()
    episode = build / 'tests' / 'abwb_fake_episode'
    assert episode.exists(), f'{episode} is not built (ninja abwb_fake_episode Controller)'
    env = dict(os.environ, PYTHONPATH=str(build / 'webots' / 'python'))
    env.pop('PYTHONUNBUFFERED', None)
    env.pop('AISLEBENCH_WEBOTS_LIBRARY', None)
    if library:
        env['AISLEBENCH_WEBOTS_LIBRARY'] = library
    command = [str(episode), '--steps', str(steps)]
    if custom_data is not None:
        command += ['--custom-data', custom_data]
    command += ['--', sys.executable, str(CONTROLLER), mode]
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=120,
                          check=True)
    return json.loads(done.stdout)


def field(result, key):
    for line in result['output'].splitlines():
        if line.startswith(key + ' '):
            return line[len(key) + 1:]
    raise AssertionError(f'no line {key!r} in:\n{result["output"]}')


def test_step_returns_minus_one_once_the_episode_ends():
    r = run('steps', steps=4)
    assert r['exit_code'] == 0, r['output']
    assert field(r, 'steps') == '3'
    assert field(r, 'time') == '0.128'
    assert field(r, 'again') == '-1'
    assert r['step_ms'] == [32, 32, 32, 32]  # step() with no argument: the basic time step


def test_unknown_device_fails_the_episode_naming_it():
    r = run('unknown')
    assert r['exit_code'] == 1
    assert r['fail_message'] == "the robot has no device named 'no_such_device'"
    assert 'unknown found' not in r['output']
    # what it printed before the library ended it reached the log (line-buffered stdout)
    assert 'looking for no_such_device' in r['output']


def test_supervisor_is_refused():
    r = run('supervisor')
    assert r['exit_code'] == 1
    assert r['fail_message'] == (
        "the robot's software may not read the simulator's truth (Supervisor refused)")
    assert 'supervisor created' not in r['output']


def test_robot_twice_prints_webots_error_and_goes_on():
    r = run('twice')
    assert r['exit_code'] == 0, r['output']
    assert 'Error: only one Robot instance can be created per controller process.' in r['output']
    assert field(r, 'stepped') == 'True'


def test_motor_position_inf_velocity_control_and_clamping():
    r = run('motors')
    assert r['exit_code'] == 0, r['output']
    first, second = r['commands']
    assert first['arm_1_joint']['target'] == 1.5
    assert first['arm_1_joint']['velocity'] == 1.95
    assert first['wheel_left_joint']['target'] == 'inf'
    assert first['wheel_left_joint']['velocity'] == -3.0
    assert second['wheel_left_joint']['velocity'] == -10.1523
    assert field(r, 'classes') == 'Motor True'
    assert field(r, 'limits') == '0.07 2.68'
    assert field(r, 'sensor') == 'wheel_left_joint_sensor True'
    assert field(r, 'same') == 'True True'
    assert field(r, 'node_type') == 'True'
    assert 'Warning: wb_motor_set_velocity()' in r['output']


def test_sensors_nan_before_the_first_sample_then_values():
    r = run('sensors')
    assert r['exit_code'] == 0, r['output']
    assert field(r, 'before') == 'True True True'
    # fake_position(device index, t) = 0.1 * index + t; arm_1_joint_sensor is device 7.
    assert field(r, 'position') == f'{0.7 + 0.032:.6f}'
    assert field(r, 'compass') == '0.032 1.0 0.0'
    assert field(r, 'gps') == '1.032 2.0 0.095'
    assert field(r, 'speed') == '0.5'
    assert field(r, 'key') == '-1 315'
    assert field(r, 'classes') == 'True True'
    assert r['commands'][0]['compass']['period'] == 32


def test_lidar_range_image_order_and_point_cloud():
    r = run('lidar')
    assert r['exit_code'] == 0, r['output']
    assert field(r, 'before') == 'True'
    assert field(r, 'ranges') == '667 1.0000 1.1000 True'
    # every 10th column is inf: [83:-83] keeps 501 values, 50 of them inf
    assert field(r, 'sliced') == '451'
    assert field(r, 'cloud') == '667 True'
    azimuth = 4.18879 / 2 - 0.5 * 4.18879 / 667
    assert field(r, 'first') == f'{math.cos(azimuth):.5f} {math.sin(azimuth):.5f} 0.00000 0'
    assert field(r, 'fov') == '4.18879 667 1 0.02 5.6 True'


def test_camera_bgra_image_array_and_recognition():
    r = run('camera')
    assert r['exit_code'] == 0, r['output']
    assert field(r, 'before') == 'True'
    assert field(r, 'image') == f'bytes {240 * 135 * 4} 240 135 2.0'
    # the fake pixel (x, y) is BGRA (x, y, x + y, 255): at (3, 5) red 8, green 5, blue 3
    assert field(r, 'rgb') == '8 5 3 5'
    assert field(r, 'array') == '240 135 8 5 3'
    assert field(r, 'objects') == '1 7 blue block 0.5 120 [0.0, 0.0, 1.0]'


def test_display_drawing_truncates_float_coordinates():
    r = run('display')
    assert r['exit_code'] == 0, r['output']
    assert field(r, 'size') == '360 360 True'
    pixels = {(p[0], p[1]): tuple(p[2:]) for p in r['display_pixels']}
    assert pixels[(10, 20)] == (255, 0, 0, 255)
    assert {k for k, v in pixels.items() if v == (0, 255, 0, 255) and k[0] < 150} == {
        (100, 100), (101, 100), (102, 100), (100, 101), (101, 101), (102, 101)}
    # '1' at (200, 200) in aislebench's 5 x 7 font: ten pixels, the top one at column 2
    assert pixels[(202, 200)] == (0, 255, 0, 255) and (201, 200) not in pixels
    assert len(pixels) == 7 + 10


def test_custom_data_both_ways():
    r = run('custom', custom_data='hello world')
    assert r['exit_code'] == 0, r['output']
    assert field(r, 'custom') == 'hello world'
    assert field(r, 'name') == 'TIAGo Steel'
    assert r['custom_data'] == 'pose 1.5 -2 0.25'


def test_library_from_the_environment_variable(tmp_path):
    r = run('steps', steps=2, library=str(tmp_path / 'missing' / 'libController.so'))
    assert r['exit_code'] == 1  # the variable wins over the build tree: the import fails
    assert 'libController.so' in r['output']
