"""A controller that aborts its interpreter after 20 steps (tests/e2e_webots_controller_test)."""
import os

from controller import Robot

robot = Robot()
for _ in range(20):
    robot.step(32)
print("aborting now")
os.abort()
