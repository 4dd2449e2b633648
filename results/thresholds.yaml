# Thresholds CI checks the CI batch (scenarios/ci.yaml) against:
#   aislebench check RUN.csv --thresholds results/thresholds.yaml --baseline results/baseline.csv
# Absolute bounds catch a robot that no longer does the task at all; relative bounds catch a
# regression against the checked-in baseline, and fail only when the change is both larger than
# the percentage AND significant at alpha (paired by seed: CI reruns the baseline's seeds).
# Every bound applies to each configuration of the batch separately.
alpha: 0.05
metrics:
  # Every episode must end by itself (no watchdog timeout, no error).
  status_ok: {rate_min: 1}
  # The reference project's route has 9 waypoints; every configuration reaches them all.
  waypoints_reached: {median_min: 9, max_decrease_pct: 5}
  drift_final_m: {mean_max: 0.25, max_increase_pct: 25}
  ate_rmse_m: {mean_max: 0.1, max_increase_pct: 25}
  cross_track_rmse_m: {mean_max: 0.15, max_increase_pct: 25}
  collisions: {mean_max: 1.5, max_increase_pct: 50}
  # The lidar map along the route (mapping.enabled in ci.yaml): the bar is 0.97.
  map_accuracy: {mean_min: 0.97, max_decrease_pct: 1}
  # The head camera (robot.sensors.camera.enabled in ci.yaml): no false detections, blocks
  # localised within 5 cm, and the six yellow blocks along the route mapped (the honey jars and
  # the green cube the route passes are distractors: detections_fp stays 0).
  detections_fp: {mean_max: 0}
  detections_fn: {mean_max: 5}
  block_loc_err_mean_m: {mean_max: 0.05, max_increase_pct: 25}
  blocks_mapped: {median_min: 6}
