# The `bitsim` command line (CLI11): one file per subcommand group.
file(GLOB BITSIM_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bitsim ${BITSIM_TOOL_SOURCES})
find_package(TBB REQUIRED)
target_link_libraries(bitsim PRIVATE bitsim_core bitsim_voxel bitsim_brep CLI11::CLI11 TBB::tbb)
