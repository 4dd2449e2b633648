# The seed's grocery store (facts.md, "The seed's store", taken from the seed project's Webots
# world): the built-in default scenario, compiled into the tool; `aislebench run` alone uses it.
# World frame: x along the aisles, y across, z up; metres, radians, seconds.
name: grocery
seed: 1
episodes: 8

world:
  # The floor: 30 x 16.1 m centred at the origin.
  floor: {size_m: [30, 16.1], center_m: [0, 0]}
  # Four walls, 0.5 m thick and 7 m high: along y at x = -15 and x = 14.5 (16.1 m long), along x
  # at y = 7.57 and y = -8.05 (29 m long, spanning x = -15 .. 14.5).
  walls:
    - {name: west_wall, center_m: [-15, 0], size_m: [0.5, 16.1], yaw_rad: 0, height_m: 7}
    - {name: east_wall, center_m: [14.5, 0], size_m: [0.5, 16.1], yaw_rad: 0, height_m: 7}
    - {name: north_wall, center_m: [-0.25, 7.57], size_m: [29, 0.5], yaw_rad: 0, height_m: 7}
    - {name: south_wall, center_m: [-0.25, -8.05], size_m: [29, 0.5], yaw_rad: 0, height_m: 7}
  # Eight cabinet units, each 15 m long (x = -3.5 .. 11.5), 0.5 m deep, 1.5 m high, open on one
  # long side. Back-to-back pairs centred on y = 3.95, 0, -3.95: the unit on the pair's +y side
  # faces +y (front_yaw_rad = pi/2), the one on the -y side faces -y. Two single units stand
  # against the long walls and face into the store. Board tops (where blocks stand) at 0.54 m and
  # 1.04 m: the blocks' centres at 0.575 and 1.075 m minus half their 0.07 m size.
  shelves:
    - {name: north_wall_unit, center_m: [4, 7.29], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: -1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
    - {name: north_island_n, center_m: [4, 4.20], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: 1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
    - {name: north_island_s, center_m: [4, 3.70], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: -1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
    - {name: middle_island_n, center_m: [4, 0.25], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: 1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
    - {name: middle_island_s, center_m: [4, -0.25], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: -1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
    - {name: south_island_n, center_m: [4, -3.70], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: 1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
    - {name: south_island_s, center_m: [4, -4.20], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: -1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
    - {name: south_wall_unit, center_m: [4, -7.29], size_m: [15, 0.5], yaw_rad: 0,
       front_yaw_rad: 1.5707963267948966, height_m: 1.5, board_heights_m: [0.54, 1.04]}
  # The table near the west wall: 5 m along y, 0.5 m along x, 1 m high.
  tables:
    - {name: table, center_m: [-13.74, 0], size_m: [0.5, 5], yaw_rad: 0, height_m: 1}
  # The 12 reachable yellow target blocks, 0.07 m cubes, centres as in the seed's world file
  # (z 0.575 = lower board, 1.075 = upper board). The file's 13th block, on the floor outside
  # the south wall at (11.547, -8.506, 0.035), cannot be reached and is left out.
  blocks:
    - {center_m: [2.620, 3.589, 0.575], size_m: 0.07}
    - {center_m: [3.505, 3.589, 1.075], size_m: 0.07}
    - {center_m: [3.499, 7.169, 1.075], size_m: 0.07}
    - {center_m: [-1.330, -4.053, 0.575], size_m: 0.07}
    - {center_m: [2.341, -3.533, 0.575], size_m: 0.07}
    - {center_m: [4.401, -3.533, 1.075], size_m: 0.07}
    - {center_m: [-0.865, 0.361, 0.575], size_m: 0.07}
    - {center_m: [-2.773, 0.310, 0.575], size_m: 0.07}
    - {center_m: [0.777, 0.370, 0.575], size_m: 0.07}
    - {center_m: [-2.665, 0.200, 1.075], size_m: 0.07}
    - {center_m: [-3.261, 3.630, 1.075], size_m: 0.07}
    - {center_m: [5.680, 7.160, 1.075], size_m: 0.07}
  # Distractors the camera sees but must not pick: the seed's store has oranges, beer bottles,
  # biscuit boxes, cans, honey jars and jam jars on the boards. Their exact poses are not in
  # facts.md, so these stand between the 0.5 m block slots (x = -3 + 0.5 k), in the middle of each
  # unit's front half, on both boards, at least 5 cm clear of every block. Sizes are typical
  # packages (axis-aligned bounding boxes); colours are linear RGB in 0..1. The honey jars are
  # amber and near-yellow but outside the seed's yellow test (G < 210/255, B > 30/255), so a
  # detector that accepts them is wrong.
  items:
    # north_wall
    - {kind: orange, center_m: [-3, 7.165, 0.58], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [-0.5, 7.165, 0.585], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [2, 7.165, 0.601], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [4.5, 7.165, 0.655], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [7, 7.165, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [9.5, 7.165, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: honey_jar, center_m: [-1.5, 7.165, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [1, 7.165, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: orange, center_m: [6, 7.165, 1.08], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [8.5, 7.165, 1.085], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [11, 7.165, 1.101], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    # north_island_n
    - {kind: can, center_m: [-2, 4.325, 0.601], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [0.5, 4.325, 0.655], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [3, 4.325, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [5.5, 4.325, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [8, 4.325, 0.67], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [10.5, 4.325, 0.58], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: honey_jar, center_m: [-3, 4.325, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [-0.5, 4.325, 1.17], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [2, 4.325, 1.08], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [4.5, 4.325, 1.085], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [7, 4.325, 1.101], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [9.5, 4.325, 1.155], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    # north_island_s
    - {kind: honey_jar, center_m: [-1, 3.575, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [1.5, 3.575, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [4, 3.575, 0.67], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [6.5, 3.575, 0.58], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [9, 3.575, 0.585], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: orange, center_m: [-2, 3.575, 1.08], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [0.5, 3.575, 1.085], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [3, 3.575, 1.101], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [5.5, 3.575, 1.155], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [8, 3.575, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [10.5, 3.575, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    # middle_island_n
    - {kind: honey_jar, center_m: [-2.5, 0.375, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [0, 0.375, 0.67], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [2.5, 0.375, 0.58], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [5, 0.375, 0.585], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [7.5, 0.375, 0.601], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [10, 0.375, 0.655], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: can, center_m: [-1, 0.375, 1.101], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [1.5, 0.375, 1.155], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [4, 0.375, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [6.5, 0.375, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [9, 0.375, 1.17], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    # middle_island_s
    - {kind: orange, center_m: [-1.5, -0.375, 0.58], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [1, -0.375, 0.585], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [3.5, -0.375, 0.601], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [6, -0.375, 0.655], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [8.5, -0.375, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [11, -0.375, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: beer_bottle, center_m: [-2.5, -0.375, 1.155], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [0, -0.375, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [2.5, -0.375, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [5, -0.375, 1.17], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [7.5, -0.375, 1.08], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [10, -0.375, 1.085], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    # south_island_n
    - {kind: jam_jar, center_m: [-3, -3.575, 0.585], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [-0.5, -3.575, 0.601], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [2, -3.575, 0.655], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [4.5, -3.575, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [7, -3.575, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [9.5, -3.575, 0.67], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: honey_jar, center_m: [-1.5, -3.575, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [1, -3.575, 1.17], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [3.5, -3.575, 1.08], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [6, -3.575, 1.085], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [8.5, -3.575, 1.101], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [11, -3.575, 1.155], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    # south_island_s
    - {kind: beer_bottle, center_m: [-2, -4.325, 0.655], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [0.5, -4.325, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [3, -4.325, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [5.5, -4.325, 0.67], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [8, -4.325, 0.58], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [10.5, -4.325, 0.585], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: biscuit_box, center_m: [-3, -4.325, 1.17], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [-0.5, -4.325, 1.08], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [2, -4.325, 1.085], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [4.5, -4.325, 1.101], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [7, -4.325, 1.155], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [9.5, -4.325, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    # south_wall
    - {kind: honey_jar, center_m: [-1, -7.165, 0.595], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [1.5, -7.165, 0.67], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}
    - {kind: orange, center_m: [4, -7.165, 0.58], size_m: [0.08, 0.08, 0.08], color_rgb: [1, 0.55, 0.05]}
    - {kind: jam_jar, center_m: [6.5, -7.165, 0.585], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [9, -7.165, 0.601], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: jam_jar, center_m: [-2, -7.165, 1.085], size_m: [0.075, 0.075, 0.09], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: can, center_m: [0.5, -7.165, 1.101], size_m: [0.066, 0.066, 0.122], color_rgb: [0.75, 0.76, 0.8]}
    - {kind: beer_bottle, center_m: [3, -7.165, 1.155], size_m: [0.065, 0.065, 0.23], color_rgb: [0.45, 0.26, 0.05]}
    - {kind: honey_jar, center_m: [5.5, -7.165, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.9, 0.78, 0.14]}
    - {kind: honey_jar, center_m: [8, -7.165, 1.095], size_m: [0.08, 0.08, 0.11], color_rgb: [0.93, 0.72, 0.1]}
    - {kind: biscuit_box, center_m: [10.5, -7.165, 1.17], size_m: [0.2, 0.06, 0.26], color_rgb: [0.8, 0.15, 0.12]}

robot:
  # Start pose in the world (facts.md): in the open space west of the shelves, facing +x.
  start: {x_m: -5.0, y_m: 0.0, yaw_rad: 0.0}
  noise:
    enabled: true  # master switch for every injected noise source
  base:
    wheel_radius_m: 0.0985     # TIAGo base (Webots TiagoBase)
    track_m: 0.4044            # nominal wheel separation, the seed's AXLE_LENGTH
    wheel_diameter_ratio: 1.0  # true D_R / D_L (UMBmark E_d); 1 = both wheels equal
    track_scale: 1.0           # true track / nominal (UMBmark E_b)
    max_wheel_speed_rad_s: 10.1523
    max_wheel_accel_rad_s2: 5.0762
  # The seed's worst problem: one wheel took about six times as long as the other to reach its
  # commanded speed. Here the left wheel is the slow one.
  wheels:
    tau_left_s: 0.6
    tau_right_s: 0.1
  # The torso lifted to 0.35 m sways and pushes the base without turning the wheels.
  sway:
    enabled: true
    mass_kg: 15.0
    frequency_hz: 1.5
    damping_ratio: 0.08
    forcing_std_n: 2.0
  sensors:
    encoders: {ticks_per_rev: 4096, noise_std_rad: 0.0}
    compass: {noise_std_rad: 0.002}
    # Hokuyo URG-04LX-UG01: 667 rays over 240 degrees, 0.02 .. 5.6 m, 10 Hz.
    lidar: {enabled: true, rays: 667, range_min_m: 0.02, range_max_m: 5.6, rate_hz: 10,
            noise_std_m: 0.01, body_mask: false, mask_first: 83, mask_last: 583}

sim:
  physics_step_s: 0.016  # Box2D step
  control_step_s: 0.032  # the seed's control step (Webots basicTimeStep)
  max_time_s: 900        # watchdog per episode

odometry:
  source: encoders  # the seed's final version; `commands` is its first, drifting one
  heading: encoders

control:
  controller: bearing      # the seed's turn-then-drive controller
  velocity_matching: false # the seed's wheel-speed matching fix, off to show the raw problem

# The seed's hand-tuned route, in the odometry frame (origin = start pose, x forward), with its
# per-waypoint action: -1 turn only, 1 grab the high block, 0 grab the low block. The ninth
# waypoint has no action in the seed's list, so it is a plain turn (-1).
mission:
  strategy: waypoints
  waypoints:
    - [0, 2.4, -1]
    - [1.16, 2.63, 1]
    - [6.724, 3.05, 0]
    - [7.342, 3.07, 1]
    - [7.34, 1.8, -1]
    - [5.72, 1.46, 0]
    - [2.6, 1.03, 1]
    - [2.52, 1.06, 0]
    - [0, 1.10]

score:
  # KITTI's 100 .. 800 m segments at 1/100 scale: a store episode drives tens of metres.
  rpe_segment_lengths_m: [1, 2, 3, 4, 5, 6, 7, 8]
