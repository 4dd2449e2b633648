# The aislebench core library: one static library per concept folder, so each builds and is
# tested on its own; aislebench_core is all of them together.
function(ab_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(ab_${name} STATIC ${M_SOURCES})
  target_include_directories(ab_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ab_${name} PUBLIC ${M_DEPS})
endfunction()

foreach(module geom rng io scenario sim stack score batch)
  add_subdirectory(${module})
endforeach()

add_library(aislebench_core INTERFACE)
target_link_libraries(aislebench_core INTERFACE ab_batch ab_stack ab_sim ab_score ab_scenario ab_rng ab_geom ab_io)
