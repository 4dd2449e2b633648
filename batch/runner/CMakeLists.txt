# batch/runner: the batch runner: episodes on threads or in isolated worker processes (forked
# from a server, a replacement after a crash), stop signals, progress and the determinism check.
file(GLOB runner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(runner SOURCES ${runner_sources}
  DEPS ab_results ab_plugins ab_episode ab_score TBB::tbb Threads::Threads)
