"""The controller of the test project's robot (tests/webots/project/worlds/shop.wbt names it):
prints its customData and the devices the world gave it, drives forward at 2 rad/s for 2
simulated seconds, then ends."""
from controller import Robot

robot = Robot()
step = int(robot.getBasicTimeStep())
print("custom data:", robot.getCustomData())
camera = robot.getDevice("camera")
display = robot.getDevice("display")
lidar = robot.getDevice("Hokuyo URG-04LX-UG01")
print("camera", camera.getWidth(), camera.getHeight(), camera.getFov(), camera.hasRecognition())
print("display", display.getWidth(), display.getHeight())
print("lidar", lidar.getHorizontalResolution(), round(lidar.getFov(), 4), lidar.getMaxRange())
for name in ("wheel_left_joint", "wheel_right_joint"):
    wheel = robot.getDevice(name)
    wheel.setPosition(float("inf"))
    wheel.setVelocity(2.0)
while robot.step(step) != -1 and robot.getTime() < 2.0:
    pass
