# Webots' controller API and the channel it speaks: controller/ is the library a Webots
# controller links or imports (C libController, the C++ classes, the Python `controller`
# package), host/ is the episode's side that runs a controller process and serves its channel.
foreach(part controller host)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
