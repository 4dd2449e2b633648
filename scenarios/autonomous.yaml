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
  # At a pre-grasp pose: creep onto the point within 2 cm, then turn to the pose's heading.
  stop_position_tolerance_m: 0.02
  # The defaults keep the base off the shelves under the 6:1 wheel lag (issue 5's collisions):
  # from rest it turns on the spot first (align_first_rad: 0.3), it slows to a stop's speed at
  # sharp turns (corner_slow_rad: 0.8), and legs to pre-grasp poses end along the shelf front
  # (mission.autonomous.approach_m: 0.6).
mission:
  strategy: autonomous
planner:
  # 0.1 m beyond the 0.272 m footprint: room for path following, and the 0.76 m gap between
  # the west wall and the table (too narrow to follow a path through) is closed.
  margin_m: 0.1
exploration:
  coverage_goal: 0.95
  budget_s: 1500
  inflation_radius_m: 0.45
