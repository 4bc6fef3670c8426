# What a bitsim process does before its work starts (huge pages for the heap), for the command
# line and the benchmarks alike.
add_library(bitsim_process STATIC huge_pages.cpp)
target_include_directories(bitsim_process PUBLIC ${PROJECT_SOURCE_DIR})

# The `bitsim` command line (CLI11): one file per subcommand group.
file(GLOB BITSIM_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BITSIM_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/huge_pages.cpp)
add_executable(bitsim ${BITSIM_TOOL_SOURCES})
find_package(TBB REQUIRED)
target_link_libraries(bitsim PRIVATE bitsim_core bitsim_engines bitsim_report bitsim_process CLI11::CLI11 TBB::tbb)
