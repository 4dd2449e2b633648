# The CI scenario: the seed's grocery store (grocery.yaml, taken whole through `base:`) with
# fewer episodes, and both the seed's controller and its velocity-matching fix, so CI sees both.
base: grocery.yaml
name: grocery-ci
seed: 1
episodes: 4

# Only the episode count and a control sweep differ from grocery.yaml, so both files measure the
# same task and share a scenario digest. Config 0 runs without, config 1 with the seed's
# wheel-speed matching.
matrix:
  control.velocity_matching: [false, true]
