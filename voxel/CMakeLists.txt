# bitsim::voxel — the narrow-band level-set engine (OpenVDB, TBB). OpenVDB types stay in this
# folder: voxel_engine.hpp is the only header other folders include.
# OpenVDB comes with a Find module only, beside its library (Debian: lib/<arch>/cmake/OpenVDB).
find_path(BITSIM_OPENVDB_MODULE_DIR FindOpenVDB.cmake PATHS ${CMAKE_SYSTEM_PREFIX_PATH} ${CMAKE_PREFIX_PATH}
          PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB lib/cmake/OpenVDB NO_DEFAULT_PATH)
list(APPEND CMAKE_MODULE_PATH ${BITSIM_OPENVDB_MODULE_DIR})
find_package(OpenVDB REQUIRED)
find_package(TBB REQUIRED)
file(GLOB BITSIM_VOXEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bitsim_voxel STATIC ${BITSIM_VOXEL_SOURCES})
set_target_properties(bitsim_voxel PROPERTIES EXPORT_NAME voxel)
target_link_libraries(bitsim_voxel PUBLIC bitsim_core PRIVATE OpenVDB::openvdb TBB::tbb)
# The sweep's vectorised loops (cylinder_sdf.cpp, polytope_sdf.cpp, carve.cpp): GCC if-converts floating-point
# selects only when it may assume they do not trap, and calls sqrt through errno unless told
# not to. Neither changes a result.
set_source_files_properties(cylinder_sdf.cpp polytope_sdf.cpp carve.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
