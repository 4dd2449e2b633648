# analysis/report: the HTML report (run data, rliable summaries, replays) with its page assets and
# the Vega libraries (third_party/vega) compiled in, so one page opens offline.
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(vega_dir ${PROJECT_SOURCE_DIR}/third_party/vega)
set(report_assets
  "vega.js=${vega_dir}/vega-6.4.0.min.js"
  "vega-lite.js=${vega_dir}/vega-lite-6.5.0.min.js"
  "vega-embed.js=${vega_dir}/vega-embed-7.3.0.min.js"
  "report.html=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.html"
  "report.css=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css"
  "report.js=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.js"
  "replay.js=${CMAKE_CURRENT_SOURCE_DIR}/assets/replay.js")
set(asset_paths)
foreach(entry ${report_assets})
  string(REGEX REPLACE "^[^=]*=" "" path "${entry}")
  list(APPEND asset_paths ${path})
endforeach()
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/report_assets_embedded.cpp)
string(REPLACE ";" "|" files_arg "${report_assets}")
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} -DNAMESPACE=ab::report_assets
          "-DFILES=${files_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${asset_paths} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the report page's assets" VERBATIM)
ab_module(report SOURCES ${report_sources} ${embedded}
  DEPS ab_compare ab_batch nlohmann_json::nlohmann_json)
