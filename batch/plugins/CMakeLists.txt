# batch/plugins: user code: plugin libraries loaded into a registry, components labelled with
# who wrote them and the breadcrumbs that name the user code running when a worker dies.
file(GLOB plugins_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(plugins SOURCES ${plugins_sources}
  DEPS ab_robot ab_scenario ab_webots_host OpenSSL::Crypto ${CMAKE_DL_LIBS})
