"""A well-behaved controller: drives forward slowly for 2 simulated seconds, then ends
(tests/e2e_webots_controller_test: its rows beside the faulty ones')."""
from controller import Robot

robot = Robot()
step = int(robot.getBasicTimeStep())
left = robot.getDevice("wheel_left_joint")
right = robot.getDevice("wheel_right_joint")
for wheel in (left, right):
    wheel.setPosition(float("inf"))
    wheel.setVelocity(1.0)
while robot.step(step) != -1 and robot.getTime() < 2.0:
    pass
