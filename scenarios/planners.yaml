# Planner × smoother study with the tool itself: the autonomous pick mission (autonomous.yaml)
# once per deterministic OMPL planner and smoother over the same 50 seeds. Every plan's length is
# scored against the exact shortest path in the same configuration space (path_ratio), with
# Bench-MR's angle over length, cusps and clearance, and the work each plan took (iterations,
# collision checks). Compare configurations with `aislebench compare`, or per config:
#   aislebench run scenarios/planners.yaml -o planners.csv --ompl-log planners.log
# Budgets are iterations, never seconds; the asymptotically optimal planners run their whole
# budget, so lazyprmstar (quadratic in its roadmap) gets a smaller one.
base: autonomous.yaml
name: grocery-planners
episodes: 50
planner:
  max_iterations: 5000
matrix:
  planner.name: [rrt, rrtconnect, rrtstar, informedrrtstar, bitstar, fmt, lazyprmstar]
  planner.smoother: [none, shortcut, bspline, seed]
