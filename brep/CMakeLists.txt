# bitsim::brep — the exact engine's geometry on CGAL (exact constructions). CGAL stays in this
# folder, in few translation units: one including corefinement takes about a minute and some
# gigabytes of memory to compile. exact_mesh.hpp is internal; other folders see only headers
# without CGAL.
find_package(CGAL REQUIRED)
if(BITSIM_SANITIZE AND NOT BITSIM_SANITIZE_EXACT_ENGINE)
  get_directory_property(brep_options COMPILE_OPTIONS)
  list(REMOVE_ITEM brep_options ${BITSIM_SANITIZER_OPTIONS})
  set_directory_properties(PROPERTIES COMPILE_OPTIONS "${brep_options}")
endif()
file(GLOB BITSIM_BREP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bitsim_brep STATIC ${BITSIM_BREP_SOURCES})
set_target_properties(bitsim_brep PROPERTIES EXPORT_NAME brep)
find_package(TBB REQUIRED)
target_link_libraries(bitsim_brep PUBLIC bitsim_core PRIVATE CGAL::CGAL TBB::tbb)
