"""A controller that exits with status 3 after 20 steps (tests/e2e_webots_controller_test)."""
import sys

from controller import Robot

robot = Robot()
for _ in range(20):
    robot.step(32)
print("leaving with status 3")
sys.exit(3)
