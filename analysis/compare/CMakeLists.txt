# analysis/compare: statistics for comparing result CSVs, rliable summaries, threshold checks, JUnit.
# Globbed: one concept per file. After batch, for its CSV reader and manifest names.
file(GLOB compare_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(compare SOURCES ${compare_sources}
  DEPS ab_batch ab_score ab_rng yaml-cpp nlohmann_json::nlohmann_json)
