# The reference project's grocery store, object for object as the reference project's Webots world
# file has it: the built-in default scenario, compiled into the tool; `aislebench run` alone uses
# it. World frame: x along the aisles, y across, z up; metres, radians, seconds.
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
  # The 10 yellow target blocks of the reference project's world file: 0.07 m cubes, base and
  # emissive colour (1, 1, 0), centres as in the file (z 0.575 = lower board, 1.075 = upper board).
  # The file's eleventh yellow block lies on the floor outside the south wall at (11.547, -8.506,
  # 0.035): it cannot be reached and is left out.
  blocks:
    - {center_m: [2.620, 3.589, 0.575], size_m: 0.07}
    - {center_m: [3.505, 3.589, 1.075], size_m: 0.07}
    - {center_m: [3.499, 7.169, 1.075], size_m: 0.07}
    - {center_m: [-1.330, -4.053, 0.575], size_m: 0.07}
    - {center_m: [2.341, -3.533, 0.575], size_m: 0.07}
    - {center_m: [4.401, -3.533, 1.075], size_m: 0.07}
    - {center_m: [-2.773, 0.310, 0.575], size_m: 0.07}
    - {center_m: [0.777, 0.370, 0.575], size_m: 0.07}
    - {center_m: [-2.665, 0.200, 1.075], size_m: 0.07}
    - {center_m: [-3.261, 3.630, 1.075], size_m: 0.07}
  # Every other object of the reference project's world file, at its pose, as axis-aligned bounding
  # boxes; colours are linear RGB in 0..1. Where the file gives no size the object is a Webots PROTO
  # and its documented shape is used (R2022b, z up): BeerBottle 0.06 x 0.232 m standing on its
  # origin, Orange a sphere of radius 0.05 centred on its origin (5 cm above the board), Can
  # 0.062 x 0.122 m centred, BiscuitBox 0.08 x 0.24 x 0.04 m stood on end (0.24 m tall, its
  # centre 0.12 m above the board). Colours the file does not give (textured PROTOs) are the
  # PROTOs' own recognition colours where they have one (BiscuitBox (0.92, 0.76, 0.3), Can
  # (0.667, 0, 0)) and else the texture's dominant colour: the Heineken bottle's green glass
  # (0.1, 0.25, 0), the file's own colour for its plain beer bottles; orange (1, 0.5, 0.05);
  # a red cereal box (0.8, 0.25, 0.1); red jam (0.55, 0.05, 0.12).
  # The honey jars are the HoneyJar PROTO's colour (0.839, 0.573, 0.106): yellow-orange, hue 38
  # degrees, green 146/255, outside the reference project's yellow test (G < 210) and the HSV
  # detector's hue band (54..66 degrees), so a detector that accepts them is wrong. Two 0.07 m cubes
  # on the boards are green (0, 1, 0): distractors of a target's size and shape.
  items:
    # beer_bottle x32
    - {kind: beer_bottle, center_m: [-3, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [-2.68, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [-2.36, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [-2.03, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [2.98, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [3.3, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [3.62, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [3.95, -0.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [-3, 3.61, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [-2.68, 3.61, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [-2.36, 3.61, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [-2.03, 3.61, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [2.06, 3.61, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [2.38, 3.61, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [2.7, 3.61, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [3.03, 3.61, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [2.06, 7.21, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [2.38, 7.21, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [2.7, 7.21, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [3.03, 7.21, 0.146], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [7.56, 7.21, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [7.88, 7.21, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [8.2, 7.21, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [8.53, 7.21, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [9.3, -7.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [9.62, -7.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [9.94, -7.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [10.27, -7.3, 0.656], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [7, -7.3, 1.156], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [7.32, -7.3, 1.156], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [7.64, -7.3, 1.156], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    - {kind: beer_bottle, center_m: [7.97, -7.3, 1.156], size_m: [0.06, 0.06, 0.232], color_rgb: [0.1, 0.25, 0]}
    # orange x4
    - {kind: orange, center_m: [-0.3, -0.3, 0.59], size_m: [0.1, 0.1, 0.1], color_rgb: [1, 0.5, 0.05]}
    - {kind: orange, center_m: [0.32, -0.3, 0.59], size_m: [0.1, 0.1, 0.1], color_rgb: [1, 0.5, 0.05]}
    - {kind: orange, center_m: [0.93, -0.3, 0.59], size_m: [0.1, 0.1, 0.1], color_rgb: [1, 0.5, 0.05]}
    - {kind: orange, center_m: [1.57, -0.3, 0.59], size_m: [0.1, 0.1, 0.1], color_rgb: [1, 0.5, 0.05]}
    # biscuit_box x8
    - {kind: biscuit_box, center_m: [-3.11, -0.31, 0.15], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    - {kind: biscuit_box, center_m: [-2.744, -0.31, 0.15], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    - {kind: biscuit_box, center_m: [-2.429, -0.31, 0.15], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    - {kind: biscuit_box, center_m: [-0.59, -0.31, 0.15], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    - {kind: biscuit_box, center_m: [10.24, -0.3, 0.66], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    - {kind: biscuit_box, center_m: [9.63, -0.3, 0.66], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    - {kind: biscuit_box, center_m: [9.11, -0.3, 0.66], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    - {kind: biscuit_box, center_m: [8.65, -0.3, 0.66], size_m: [0.08, 0.04, 0.24], color_rgb: [0.92, 0.76, 0.3]}
    # can x4
    - {kind: can, center_m: [7.69, 0.3, 0.601], size_m: [0.062, 0.062, 0.122], color_rgb: [0.666667, 0, 0]}
    - {kind: can, center_m: [8.09, 0.3, 0.601], size_m: [0.062, 0.062, 0.122], color_rgb: [0.666667, 0, 0]}
    - {kind: can, center_m: [8.57, 0.3, 0.601], size_m: [0.062, 0.062, 0.122], color_rgb: [0.666667, 0, 0]}
    - {kind: can, center_m: [9.04, 0.3, 0.601], size_m: [0.062, 0.062, 0.122], color_rgb: [0.666667, 0, 0]}
    # cereal_box x54
    - {kind: cereal_box, center_m: [-2.35, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.92, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.45, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-0.933, 0.295, 0.69], size_m: [0.106, 0.209, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-0.42, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [5.3, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [5.82, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [6.51, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [7.17, 0.3, 0.69], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [1.37, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [1.8, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [2.27, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [2.8, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [3.3, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [9.02, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [9.54, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [10.23, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [10.89, -3.72, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-3.25, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-2.82, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-2.35, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.82, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.32, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [4.4, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [4.92, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [5.61, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [6.27, -7.17, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-3.25, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-2.824, -0.32, 0.18], size_m: [0.081, 0.201, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-2.349, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.82, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.32, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [4.4, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [4.92, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [5.61, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [6.27, -0.32, 0.18], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-0.2, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [0.23, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [0.7, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [1.23, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [1.73, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [7.45, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [7.97, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [8.66, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [9.32, 3.58, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-3.3, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-2.87, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-2.4, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.87, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [-1.37, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [4.35, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [4.87, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [5.56, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    - {kind: cereal_box, center_m: [6.22, 7.24, 1.19], size_m: [0.08, 0.2, 0.3], color_rgb: [0.8, 0.25, 0.1]}
    # honey_jar x10
    - {kind: honey_jar, center_m: [-3.1, -0.37, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [-2.74, -0.37, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [-2.42, -0.37, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [-1.74, -0.37, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [-2.09, -0.37, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [-0.1, 3.63, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [0.26, 3.63, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [0.58, 3.63, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [1.26, 3.63, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    - {kind: honey_jar, center_m: [0.91, 3.63, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.839216, 0.572549, 0.105882]}
    # jam_jar x30
    - {kind: jam_jar, center_m: [3.16, 0.3, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [3.51, 0.3, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [2.6, 0.3, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [2.11, 0.3, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [1.54, 0.3, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [2.13, 0.3, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [1.55, 0.3, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [2.57, 0.3, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [3.15, 0.3, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [3.53, 0.3, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [3.5, 0.3, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [3.13, 0.3, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [2.56, 0.3, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [2.05, 0.3, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [1.46, 0.3, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [11.11, 4.34, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [11.46, 4.34, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [10.55, 4.34, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [10.06, 4.34, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [9.49, 4.34, 0.597], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [10.08, 4.34, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [9.5, 4.34, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [10.52, 4.34, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [11.1, 4.34, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [11.48, 4.34, 1.097], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [11.45, 4.34, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [11.08, 4.34, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [10.51, 4.34, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [10, 4.34, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    - {kind: jam_jar, center_m: [9.41, 4.34, 0.087], size_m: [0.09, 0.09, 0.115], color_rgb: [0.55, 0.05, 0.12]}
    # green_cube x2
    - {kind: green_cube, center_m: [-0.865, 0.361, 0.575], size_m: [0.07, 0.07, 0.07], color_rgb: [0, 1, 0]}
    - {kind: green_cube, center_m: [5.68, 7.16, 1.075], size_m: [0.07, 0.07, 0.07], color_rgb: [0, 1, 0]}

robot:
  # Start pose in the world file: in the open space west of the shelves, facing +x.
  start: {x_m: -5.0, y_m: 0.0, yaw_rad: 0.0}
  noise:
    enabled: true  # master switch for every injected noise source
  base:
    wheel_radius_m: 0.0985     # TIAGo base (Webots TiagoBase)
    track_m: 0.4044            # nominal wheel separation, the reference project's AXLE_LENGTH
    wheel_diameter_ratio: 1.0  # true D_R / D_L (UMBmark E_d); 1 = both wheels equal
    track_scale: 1.0           # true track / nominal (UMBmark E_b)
    max_wheel_speed_rad_s: 10.1523
    max_wheel_accel_rad_s2: 5.0762
    # The rubber tyres: 10 N more load shrinks a wheel's rolling radius by 0.1 mm (0.1 %). Load
    # moves to the outer wheel in every turn, through the base's centre of mass (com_height_m)
    # and the torso's, which the lift raises: the odometry, counting radians, drifts.
    com_height_m: 0.15
    rolling_radius_stiffness_n_per_m: 1.0e5
  # The reference project's worst problem: "one [wheel] would take nearly six times as long as the
  # other to reach said speed ... even as both started from 0". Here the left motor is the weak one:
  # six times the right's lag and a sixth of its acceleration while speeding up (its gearbox's
  # friction eats most of the torque; braking, friction helps, and both reach the TIAGo's
  # 5.0762 rad/s^2). From rest with equal commands its speed curve is the right wheel's, six times
  # slower, at every commanded speed: to 2 rad/s the encoders show the right wheel within 5 %
  # after 0.48 s and the left after 2.69 s (5.6 times); to the 5 rad/s drive speed 0.99 s and
  # 5.76 s (5.8 times)
  # (tests/sim_wheel_lag_default_test).
  wheels:
    tau_left_s: 0.6
    tau_right_s: 0.1
    accel_share_left: 0.16667
    accel_share_right: 1.0
  # The torso lifted to 0.35 m sways and pushes the base without turning the wheels. Its
  # centre of mass stands com_height_m above the floor with the lift down, plus the lift: the
  # higher it stands, the more load its lean and its pull move between the wheels, and the more
  # the base's path differs from what the encoders count ("marginally changes the
  # speed/trajectory of the robot without impacting the wheel speed").
  sway:
    enabled: true
    mass_kg: 15.0
    com_height_m: 0.85
    frequency_hz: 1.5
    damping_ratio: 0.08
    forcing_std_n: 2.0
  sensors:
    encoders: {ticks_per_rev: 4096, noise_std_rad: 0.0}
    compass: {noise_std_rad: 0.002}
    # Hokuyo URG-04LX-UG01: 667 rays over 240 degrees, 0.02 .. 5.6 m, 10 Hz.
    lidar: {enabled: true, rays: 667, range_min_m: 0.02, range_max_m: 5.6, rate_hz: 10,
            noise_std_m: 0.01, body_mask: false, mask_first: 83, mask_last: 583}
    # The reference project's head camera: 240 x 135 pixels (the rest:
    # sim/scenario/camera_params.hpp).
    camera: {enabled: true}

sim:
  physics_step_s: 0.016  # Box2D step
  control_step_s: 0.032  # the reference project's control step (Webots basicTimeStep)
  max_time_s: 1800       # watchdog per episode

odometry:
  source: encoders  # the reference project's final version; `commands` is its first, drifting one
  # The built-in stack takes its heading from the compass: the encoders' heading (the reference
  # project's, scenarios/reference-waypoints.yaml) drifts with every turn's load transfer.
  heading: compass

# The main job: the autonomous pick mission (robot/stack/autonomous_mission.hpp). The robot is
# given the store plan (walls, shelves, table) but not the blocks. It explores with frontier
# goals on its lidar map while the head camera maps yellow blocks, plans with OMPL to a
# pre-grasp pose beside each mapped block's shelf, grasps it by IK after a close look, drops it
# in the basket and goes on. scenarios/reference-waypoints.yaml is the reference project's own
# hand-tuned route.
mission:
  strategy: autonomous
mapping:
  enabled: true
arm:
  strategy: ik
control:
  # The reference project's bearing controller turns on the spot at every bend of a planned path;
  # pure pursuit follows the smoothed path.
  controller: pure_pursuit
  velocity_matching: false # the reference project's wheel-speed matching fix (bearing only)
  # At a pre-grasp pose: creep onto the point within 2 cm, then turn to the pose's heading.
  stop_position_tolerance_m: 0.02
  # The defaults keep the base off the shelves under the wheel lag: from rest it turns on the
  # spot first (align_first_rad: 0.3), it slows to a stop's speed at sharp turns
  # (corner_slow_rad: 0.8), and legs to pre-grasp poses end along the shelf front
  # (mission.autonomous.approach_m: 0.6).
planner:
  # 0.1 m beyond the 0.272 m footprint: room for path following, and the 0.76 m gap between
  # the west wall and the table (too narrow to follow a path through) is closed.
  margin_m: 0.1
exploration:
  coverage_goal: 0.95
  budget_s: 1500
  inflation_radius_m: 0.45

score:
  # KITTI's 100 .. 800 m segments at 1/100 scale: a store episode drives tens of metres.
  rpe_segment_lengths_m: [1, 2, 3, 4, 5, 6, 7, 8]
