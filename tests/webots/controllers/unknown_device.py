"""A controller that asks for a device the TIAGo does not have (tests/e2e_webots_controller_test)."""
from controller import Robot

robot = Robot()
robot.step(32)
laser = robot.getDevice("laser_9000")
laser.enable(32)
while robot.step(32) != -1:
    pass
