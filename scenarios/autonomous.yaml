# The autonomous pick mission in the reference project's grocery store: the built-in store's own
# mission (grocery.yaml, taken whole through `base:`, describes it) over 50 seeds.
base: grocery.yaml
name: autonomous
seed: 1
episodes: 50
