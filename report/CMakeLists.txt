# bitsim::report — `bitsim report`: results folders in, one self-contained page and its data out
# (docs/report.md). Chart.js (Debian's libjs-chart.js) and three.js with its orbit controls
# (libjs-three) go into the binary with the page's own script and style, so the page needs no file
# and no network.
find_file(BITSIM_CHARTJS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH
          DOC "Chart.js 3 (Debian: libjs-chart.js), embedded into the report page")
if(NOT BITSIM_CHARTJS)
  message(FATAL_ERROR "Chart.js not found (install libjs-chart.js, or set BITSIM_CHARTJS to chart.min.js)")
endif()
find_file(BITSIM_THREEJS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
          DOC "three.js r111 (Debian: libjs-three), embedded into the report page")
find_file(BITSIM_THREEJS_ORBIT OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH
          DOC "three.js's OrbitControls, the script form (Debian: libjs-three), embedded into the report page")
if(NOT BITSIM_THREEJS OR NOT BITSIM_THREEJS_ORBIT)
  message(FATAL_ERROR "three.js not found (install libjs-three, or set BITSIM_THREEJS to three.min.js and "
                      "BITSIM_THREEJS_ORBIT to examples/js/controls/OrbitControls.js)")
endif()
set(page ${CMAKE_CURRENT_SOURCE_DIR}/page)
set(assets chartjs=${BITSIM_CHARTJS} threejs=${BITSIM_THREEJS} orbit=${BITSIM_THREEJS_ORBIT}
           page_html=${page}/index.html page_js=${page}/report.js page_css=${page}/report.css)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${assets}" -DOUT=${generated} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${BITSIM_CHARTJS} ${BITSIM_THREEJS} ${BITSIM_THREEJS_ORBIT} ${page}/index.html ${page}/report.js ${page}/report.css
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the report page's assets"
  VERBATIM)
add_library(bitsim_report STATIC report_data.cpp report_page.cpp report_figures.cpp refinement.cpp rubbing_view.cpp ${generated})
target_link_libraries(bitsim_report PUBLIC bitsim_core)
