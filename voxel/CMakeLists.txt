# bitsim::voxel — the narrow-band level-set engine (OpenVDB, TBB). OpenVDB types stay in this
# folder: voxel_engine.hpp is the only header other folders include.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB /usr/lib/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(TBB REQUIRED)
file(GLOB BITSIM_VOXEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bitsim_voxel STATIC ${BITSIM_VOXEL_SOURCES})
target_link_libraries(bitsim_voxel PUBLIC bitsim_core PRIVATE OpenVDB::openvdb TBB::tbb)
# The sweep's vectorised loops (cylinder_sdf.cpp, polytope_sdf.cpp, carve.cpp): GCC if-converts floating-point
# selects only when it may assume they do not trap, and calls sqrt through errno unless told
# not to. Neither changes a result.
set_source_files_properties(cylinder_sdf.cpp polytope_sdf.cpp carve.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
