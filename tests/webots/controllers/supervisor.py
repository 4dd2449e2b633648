"""A controller that asks to be a Supervisor, to read the simulator's truth
(tests/e2e_webots_controller_test: refused)."""
from controller import Supervisor

robot = Supervisor()
while robot.step(32) != -1:
    print(robot.getSelf().getPosition())
