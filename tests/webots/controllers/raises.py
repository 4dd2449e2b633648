"""A controller that raises an uncaught exception after 20 steps (tests/e2e_webots_controller_test)."""
from controller import Robot

robot = Robot()
for _ in range(20):
    robot.step(32)
raise ValueError("the controller gave up at step 20")
