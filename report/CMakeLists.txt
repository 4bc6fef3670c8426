# bitsim::report — `bitsim report`: results folders in, one self-contained page and its data out
# (docs/report.md). Chart.js comes from Debian's libjs-chart.js and goes into the binary with the
# page's own script and style, so the page needs no file and no network.
find_file(BITSIM_CHARTJS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH
          DOC "Chart.js 3 (Debian: libjs-chart.js), embedded into the report page")
if(NOT BITSIM_CHARTJS)
  message(FATAL_ERROR "Chart.js not found (install libjs-chart.js, or set BITSIM_CHARTJS to chart.min.js)")
endif()
set(page ${CMAKE_CURRENT_SOURCE_DIR}/page)
set(assets chartjs=${BITSIM_CHARTJS} page_html=${page}/index.html page_js=${page}/report.js page_css=${page}/report.css)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${assets}" -DOUT=${generated} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${BITSIM_CHARTJS} ${page}/index.html ${page}/report.js ${page}/report.css
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the report page's assets"
  VERBATIM)
add_library(bitsim_report STATIC report_data.cpp report_page.cpp report_figures.cpp ${generated})
target_link_libraries(bitsim_report PUBLIC bitsim_core)
