# bitsim::core — plain data, bit model, kinematics, stepping, forces, config, writers, one
# folder per concern (docs/design.md, "Source layout"). No OpenVDB or CGAL here.
file(GLOB_RECURSE BITSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bitsim_core STATIC ${BITSIM_CORE_SOURCES})
target_include_directories(bitsim_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bitsim>)
set_target_properties(bitsim_core PROPERTIES EXPORT_NAME core)
if(BITSIM_SANITIZE)
  # Instrumented libraries need the sanitizers' runtimes wherever they are linked, an installed
  # build's consumers included.
  target_link_options(bitsim_core INTERFACE -fsanitize=address,undefined)
endif()
target_link_libraries(bitsim_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(bitsim_core PUBLIC BITSIM_VERSION="${PROJECT_VERSION}")
