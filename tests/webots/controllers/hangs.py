"""A controller that stops calling step after 20 steps and waits forever
(tests/e2e_webots_controller_test: the step wall limit ends it)."""
import time

from controller import Robot

robot = Robot()
for _ in range(20):
    robot.step(32)
while True:
    time.sleep(1)
