"""The controller of the test project's robot (tests/webots/project/worlds/shop.wbt names it):
drives forward at 2 rad/s for 2 simulated seconds, reporting its customData, then ends."""
from controller import Robot

robot = Robot()
step = int(robot.getBasicTimeStep())
print("custom data:", robot.getCustomData())
for name in ("wheel_left_joint", "wheel_right_joint"):
    wheel = robot.getDevice(name)
    wheel.setPosition(float("inf"))
    wheel.setVelocity(2.0)
while robot.step(step) != -1 and robot.getTime() < 2.0:
    pass
