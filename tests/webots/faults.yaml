# Webots controllers that fail, each in a configuration of its own beside a well-behaved one
# (tests/e2e_webots_controller_test): each failure must cost its rows only, and say what happened.
base: ../../scenarios/reference-waypoints.yaml
name: webots-faults
episodes: 2
program:
  name: webots
  params: {step_wall_limit_s: 3}
sim:
  max_time_s: 4
matrix:
  program.params.controller:
    - controllers/steady.py
    - controllers/raises.py
    - controllers/aborts.py
    - controllers/exits.py
    - controllers/hangs.py
    - controllers/unknown_device.py
    - controllers/supervisor.py
