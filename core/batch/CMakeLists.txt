# core/batch: episodes, seeding, worker pool, CSV and manifest writers, merge.
# Globbed so that each concept file joins the library when it lands.
file(GLOB batch_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(batch SOURCES ${batch_sources} DEPS ab_sim ab_camera ab_arm ab_mapping ab_stack ab_score ab_scenario nlohmann_json::nlohmann_json TBB::tbb Threads::Threads
  OpenSSL::Crypto ${CMAKE_DL_LIBS})
