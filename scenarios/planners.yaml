# Planner × smoother study with the tool itself, planner only (mission.strategy: plan_queries):
# per episode a seeded chain of mission.queries.count goals drawn uniformly over the store
# plan's configuration space, each at least min_distance_m from its start and planned from the
# goal before, once per deterministic OMPL planner and smoother. No driving, no camera, no map:
# a configuration of 50 episodes takes seconds, where the whole pick mission (autonomous.yaml)
# takes minutes. Every plan's length is scored against the exact shortest path in the same
# configuration space (path_ratio), with Bench-MR's angle over length, cusps and clearance, and
# the work each plan took (iterations, collision checks). The table per configuration:
#   aislebench run scenarios/planners.yaml -o planners.csv --ompl-log planners.log
#   aislebench summarize planners.csv
# Budgets are iterations, never seconds; the asymptotically optimal planners run their whole
# budget, so lazyprmstar (quadratic in its roadmap) sets it: 2000 iterations for every planner
# (the table compares equal budgets) and 15 queries per episode make the 36 configurations x 50
# episodes about 20 min of CPU (5000 iterations x 20 queries: about 66 min, lazyprmstar alone
# half of it). fmt spends most of 2000 iterations on its 1000 samples and fails about 2 of 3
# queries: give it more iterations, or fewer planner.fmt_samples, to study it on its own.
base: grocery.yaml
name: planners
seed: 1
episodes: 50
# Planning only: no camera frames, no lidar map.
robot:
  sensors:
    camera: {enabled: false}
mapping:
  enabled: false
mission:
  strategy: plan_queries
  queries:
    count: 15
    min_distance_m: 3.0
planner:
  # The pick mission's configuration space (autonomous.yaml): 0.1 m beyond the 0.272 m
  # footprint, which closes the 0.76 m gap between the west wall and the table.
  margin_m: 0.1
  max_iterations: 2000
matrix:
  planner.name: [rrt, rrtconnect, rrtstar, informedrrtstar, rrtsharp, bitstar, abitstar,
                 lazyprmstar, fmt]
  planner.smoother: [none, shortcut, bspline, goal_progress]
