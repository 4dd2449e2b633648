# The lifted torso and odometry drift: laps of a 10 m x 2 m loop on the open floor west of the
# shelves with the torso down (0 m) and lifted to its 0.35 m top, as the reference project kept it,
# over one, two and four laps (24, 48 and 97 m). In every turn load moves to the outer wheel, more
# the higher the torso's centre of mass stands, and a loaded wheel rolls a little less far than its
# encoder counts: the sway "marginally changes the speed/trajectory of the robot without impacting
# the wheel speed", and the error grows with the path. Compare drift_final_m and drift_per_100m_m
# across the configs (the reference project's odometry: heading from the encoders).
base: grocery.yaml
name: sway-torso
episodes: 50

robot:
  start: {x_m: -9.0, y_m: -6.0, yaw_rad: 1.5707963267948966}  # facing the north wall, 13 m away
  sensors:
    camera: {enabled: false}
mapping:
  enabled: false
sim:
  max_time_s: 900
odometry:
  heading: encoders

# In the odometry frame (x forward = north, y left = west): the loop turns right, over open floor.
mission:
  strategy: waypoints
  waypoints: [[10, 0], [10, -2], [0, -2], [0, 0]]

matrix:
  arm.torso_m: [0.0, 0.35]
  mission.waypoints:
    - [[10, 0], [10, -2], [0, -2], [0, 0]]
    - [[10, 0], [10, -2], [0, -2], [0, 0], [10, 0], [10, -2], [0, -2], [0, 0]]
    - [[10, 0], [10, -2], [0, -2], [0, 0], [10, 0], [10, -2], [0, -2], [0, 0],
       [10, 0], [10, -2], [0, -2], [0, 0], [10, 0], [10, -2], [0, -2], [0, 0]]
