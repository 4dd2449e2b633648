# The robot_abi test: the plugin ABI is guarded mechanically. It hashes the declarations of
# every header a plugin compiles against (the closure of the project's includes of
# robot/api/plugin_api.hpp: robot/api, robot/geom, robot/rng), with comments and
# spacing stripped, and fails when the digest differs from the one recorded for the current
# AISLEBENCH_PLUGIN_ABI in robot/api/plugin_abi.txt: a change to those headers (a virtual
# added, a field moved) must come with a bump. Run as
#   cmake -DSOURCE_DIR=<repository root> -P cmake/check_robot_abi.cmake
# (-DPRINT=ON only prints the digest).
cmake_minimum_required(VERSION 3.20)
set(root "robot/api/plugin_api.hpp")
set(todo ${root})
set(headers "")
while(todo)
  list(POP_FRONT todo h)
  if(h IN_LIST headers)
    continue()
  endif()
  if(NOT EXISTS "${SOURCE_DIR}/${h}")
    message(FATAL_ERROR "robot ABI: ${h} (included by a plugin header) does not exist")
  endif()
  list(APPEND headers ${h})
  file(STRINGS "${SOURCE_DIR}/${h}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[\"<]((robot|sim|batch|webots)/[^\">]+)[\">]")
      list(APPEND todo "${CMAKE_MATCH_1}")
    endif()
  endforeach()
endwhile()
list(SORT headers)

set(text "")
foreach(h ${headers})
  file(READ "${SOURCE_DIR}/${h}" body)
  # The version line itself is not part of what it versions.
  string(REGEX REPLACE "#define AISLEBENCH_PLUGIN_ABI [0-9]+" "" body "${body}")
  string(REGEX REPLACE "//[^\n]*" "" body "${body}")
  string(REGEX REPLACE "[ \t\r\n]+" " " body "${body}")
  string(APPEND text "${h}:${body}\n")
endforeach()
string(SHA256 digest "${text}")

file(STRINGS "${SOURCE_DIR}/robot/api/plugin_api.hpp" abi_line
     REGEX "^#define AISLEBENCH_PLUGIN_ABI [0-9]+")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" abi "${abi_line}")
if(PRINT)
  message(STATUS "robot ABI ${abi}: sha256 ${digest} over ${headers}")
  return()
endif()

file(STRINGS "${SOURCE_DIR}/robot/api/plugin_abi.txt" recorded REGEX "^[a-z]")
set(recorded_abi "")
set(recorded_digest "")
foreach(line IN LISTS recorded)
  if(line MATCHES "^abi ([0-9]+)$")
    set(recorded_abi ${CMAKE_MATCH_1})
  elseif(line MATCHES "^sha256 ([0-9a-f]+)$")
    set(recorded_digest ${CMAKE_MATCH_1})
  endif()
endforeach()
if(NOT digest STREQUAL recorded_digest)
  if(abi STREQUAL recorded_abi)
    math(EXPR next "${abi} + 1")
    message(FATAL_ERROR
            "robot ABI: the plugin headers changed but AISLEBENCH_PLUGIN_ABI is still ${abi} "
            "(digest ${digest}, recorded ${recorded_digest}). A plugin built against ABI ${abi} "
            "would load and call the wrong code: bump AISLEBENCH_PLUGIN_ABI to ${next} in "
            "robot/api/plugin_api.hpp and record `abi ${next}` and `sha256 ${digest}` in "
            "robot/api/plugin_abi.txt.")
  endif()
  message(FATAL_ERROR "robot ABI: AISLEBENCH_PLUGIN_ABI is ${abi}; record `abi ${abi}` and "
                      "`sha256 ${digest}` in robot/api/plugin_abi.txt")
endif()
if(NOT abi STREQUAL recorded_abi)
  message(FATAL_ERROR "robot ABI: AISLEBENCH_PLUGIN_ABI is ${abi} but robot/api/plugin_abi.txt "
                      "records abi ${recorded_abi} for these headers (the headers did not change: "
                      "keep the number, or record the new one)")
endif()
list(LENGTH headers n)
message(STATUS "robot ABI ${abi}: the ${n} plugin headers match their recorded digest")
