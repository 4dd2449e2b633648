# One static library per concept folder (robot/arm, sim/world, batch/runner, ...), so each builds
# and is tested on its own; aislebench_core is all of them together (cmake/install.cmake).
# Sources include each other from the project's root ("robot/api/..."); an installed consumer
# includes the same paths from include/aislebench.
set(ab_include_dirs $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                    $<INSTALL_INTERFACE:include/aislebench>)

# ab_module(name SOURCES ... DEPS ...): the static library ab_<name>, recorded in the global
# property AB_MODULES (what aislebench_core links and cmake --install installs).
function(ab_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(ab_${name} STATIC ${M_SOURCES})
  target_include_directories(ab_${name} PUBLIC ${ab_include_dirs})
  target_link_libraries(ab_${name} PUBLIC ${M_DEPS})
  set_property(GLOBAL APPEND PROPERTY AB_MODULES ab_${name})
endfunction()

# ab_header_module(name DEPS ...): a header-only folder as an INTERFACE library.
function(ab_header_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  add_library(ab_${name} INTERFACE)
  target_include_directories(ab_${name} INTERFACE ${ab_include_dirs})
  target_link_libraries(ab_${name} INTERFACE ${M_DEPS})
  set_property(GLOBAL APPEND PROPERTY AB_MODULES ab_${name})
endfunction()

# ab_subdirectories(a b c): each folder that has a CMakeLists.txt, in the order given.
macro(ab_subdirectories)
  foreach(_ab_dir ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_ab_dir}/CMakeLists.txt)
      add_subdirectory(${_ab_dir})
    endif()
  endforeach()
endmacro()
