# sim/: the simulator's side: the scenario, the simulated world and camera (the truth), the
# scores, an episode (the world stepped with a robot program) and its grading.
ab_subdirectories(scenario score world camera grading episode)
