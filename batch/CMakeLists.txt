# batch/: many episodes: user code loaded as plugins (plugins/), result files (results/) and the
# runner with its worker processes (runner/). ab_batch is all of it with the episode.
ab_subdirectories(plugins results runner)
ab_header_module(batch DEPS ab_runner ab_results ab_plugins ab_episode ab_grading)
