"""A test controller in Python against Webots' R2023 API (`from controller import ...`), for
tests/python/test_webots_controller.py: its first argument names the behaviour to show, and it
prints what it read, one "key value" a line."""
import math
import sys

from controller import GPS, Camera, Compass, Display, Keyboard, Lidar, LidarPoint, Motor, Node
from controller import PositionSensor, Robot, Supervisor


def steps(robot):
    count = 0
    while robot.step() != -1:
        count += 1
    print('steps', count)
    print('time', f'{robot.getTime():.3f}')
    print('again', robot.step(32))


def motors(robot):
    arm = robot.getDevice('arm_1_joint')
    wheel = robot.getDevice('wheel_left_joint')
    print('classes', type(arm).__name__, isinstance(arm, Motor))
    arm.setPosition(1.0)
    arm.setPosition(1.5)
    arm.setVelocity(100)
    wheel.setPosition(float('inf'))
    wheel.setVelocity(-3)
    print('max_velocity', arm.getMaxVelocity())
    print('limits', arm.getMinPosition(), arm.getMaxPosition())
    sensor = wheel.getPositionSensor()
    print('sensor', sensor.getName(), isinstance(sensor, PositionSensor))
    print('same', sensor is robot.getDevice('wheel_left_joint_sensor'), sensor.getMotor() is wheel)
    print('node_type', arm.getNodeType() == Node.ROTATIONAL_MOTOR)
    robot.step(32)
    wheel.setVelocity(-20)
    robot.step(32)


def sensors(robot):
    sensor = robot.getDevice('arm_1_joint_sensor')
    compass = robot.getDevice('compass')
    gps = robot.getDevice('gps')
    keyboard = robot.getKeyboard()
    for device in (sensor, compass, gps, keyboard):
        device.enable(32)
    print('before', math.isnan(sensor.getValue()), math.isnan(compass.getValues()[0]),
          math.isnan(gps.getSpeed()))
    robot.step(32)
    print('position', f'{sensor.getValue():.6f}')
    print('compass', *compass.getValues())
    print('gps', *gps.getValues())
    print('speed', gps.getSpeed())
    print('key', keyboard.getKey(), Keyboard.UP)
    print('classes', isinstance(compass, Compass), isinstance(gps, GPS))


def lidar(robot):
    device = robot.getDevice('Hokuyo URG-04LX-UG01')
    device.enable(32)
    device.enablePointCloud()
    print('before', device.getRangeImage() is None)
    robot.step(32)
    ranges = device.getRangeImage()
    print('ranges', len(ranges), f'{ranges[0]:.4f}', f'{ranges[100]:.4f}', math.isinf(ranges[9]))
    print('sliced', len([r for r in ranges[83:-83] if r != float('inf')]))
    cloud = device.getPointCloud()
    print('cloud', len(cloud), isinstance(cloud[0], LidarPoint))
    print('first', f'{cloud[0].x:.5f}', f'{cloud[0].y:.5f}', f'{cloud[0].z:.5f}', cloud[0].layer_id)
    print('fov', device.getFov(), device.getHorizontalResolution(), device.getNumberOfLayers(),
          device.getMinRange(), device.getMaxRange(), isinstance(device, Lidar))


def camera(robot):
    device = robot.getDevice('camera')
    device.enable(32)
    device.recognitionEnable(32)
    print('before', device.getImage() is None)
    robot.step(32)
    image = device.getImage()
    width = device.getWidth()
    print('image', type(image).__name__, len(image), width, device.getHeight(), device.getFov())
    print('rgb', Camera.imageGetRed(image, width, 3, 5), Camera.imageGetGreen(image, width, 3, 5),
          Camera.imageGetBlue(image, width, 3, 5), Camera.imageGetGray(image, width, 3, 5))
    array = device.getImageArray()
    print('array', len(array), len(array[0]), *array[3][5])
    objects = device.getRecognitionObjects()
    print('objects', len(objects), objects[0].getId(), objects[0].getModel(),
          objects[0].getPosition()[0], objects[0].getPositionOnImage()[0], objects[0].getColors())


def display(robot):
    device = robot.getDevice('display')
    print('size', device.getWidth(), device.getHeight(), isinstance(device, Display))
    device.setColor(0xFF0000)
    device.drawPixel(10.9, 20.2)  # truncated to (10, 20)
    device.setColor(0x00FF00)
    device.fillRectangle(100, 100, 3, 2)
    device.drawText('1', 200.7, 200.2)
    robot.step(32)


def custom(robot):
    print('custom', robot.getCustomData())
    print('name', robot.getName())
    robot.setCustomData('pose 1.5 -2 0.25')
    robot.step(32)


def twice(robot):
    second = Robot()
    robot.step(32)
    print('stepped', second is not robot)


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else 'steps'
    if mode == 'supervisor':
        Supervisor()
        print('supervisor created')
        return
    robot = Robot()
    if mode == 'unknown':
        print('looking for no_such_device')
        robot.getDevice('no_such_device')
        print('unknown found')
        return
    globals()[mode](robot)


main()
