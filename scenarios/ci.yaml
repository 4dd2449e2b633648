# The CI scenario: the seed's grocery store (grocery.yaml, taken whole through `base:`) with
# fewer episodes, the head camera and the lidar map on, and both the seed's controller and its
# velocity-matching fix, so CI sees every part that writes a column.
base: grocery.yaml
name: grocery-ci
seed: 1
# Twelve seeds per configuration: with fewer, a paired Wilcoxon test cannot reach p < 0.01, so
# `check`'s relative bounds against results/baseline.csv could never fail.
episodes: 12

robot:
  sensors:
    camera: {enabled: true}
mapping:
  enabled: true

# Config 0 runs without, config 1 with the seed's wheel-speed matching.
matrix:
  control.velocity_matching: [false, true]
