# The autonomous pick mission in the seed's grocery store (grocery.yaml, taken whole through
# `base:`): the robot is given the store plan (walls, shelves, tables) but not the blocks. It
# explores with frontier goals on its lidar map while the head camera maps yellow blocks, plans
# with OMPL to a pre-grasp pose beside each mapped block's shelf, grasps it by IK after a close
# look, drops it in the basket and goes on (core/stack/autonomous_mission.hpp).
base: grocery.yaml
name: grocery-autonomous
seed: 1
episodes: 50

sim:
  max_time_s: 1800
robot:
  sensors:
    camera: {enabled: true}
mapping:
  enabled: true
arm:
  strategy: ik
control:
  # The seed's bearing controller turns on the spot at every bend of a planned path; pure
  # pursuit follows the smoothed path.
  controller: pure_pursuit
mission:
  strategy: autonomous
exploration:
  coverage_goal: 0.95
  budget_s: 1500
