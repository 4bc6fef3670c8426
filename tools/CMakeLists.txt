# What a bitsim process does before its work starts (huge pages for the heap), for the command
# line and the benchmarks alike.
add_library(bitsim_process STATIC huge_pages.cpp)
target_include_directories(bitsim_process PUBLIC ${PROJECT_SOURCE_DIR})

# The `bitsim` command line (CLI11): one file per subcommand group, in a library that the Python
# module (python/) runs its cases and sweeps through too, and main.cpp.
file(GLOB BITSIM_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BITSIM_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/huge_pages.cpp ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(bitsim_commands STATIC ${BITSIM_TOOL_SOURCES})
find_package(TBB REQUIRED)
target_link_libraries(bitsim_commands PUBLIC bitsim_core bitsim_engines bitsim_report CLI11::CLI11 TBB::tbb)
add_executable(bitsim main.cpp)
target_link_libraries(bitsim PRIVATE bitsim_commands bitsim_process)

# The man page, from `bitsim --help` and each subcommand's (help2man), where help2man is present
# (scripts/package-deb.sh installs it); cmake/install.cmake installs it. It is written each time
# the binary is linked, so that a build of the `bitsim` target alone (scripts/test-sanitize.sh
# builds named targets) has the page its install needs; the include file relinks it.
find_program(BITSIM_HELP2MAN help2man)
if(BITSIM_HELP2MAN)
  set(include_file ${PROJECT_SOURCE_DIR}/cmake/bitsim.h2m)
  set_property(TARGET bitsim APPEND PROPERTY LINK_DEPENDS ${include_file})
  add_custom_command(
    TARGET bitsim POST_BUILD
    COMMAND ${BITSIM_HELP2MAN} --no-info --section=1 --version-string=${PROJECT_VERSION}
            "--name=3D PDC drill-bit simulator" --include=${include_file}
            --output=${PROJECT_BINARY_DIR}/bitsim.1 $<TARGET_FILE:bitsim>
    COMMENT "Writing the man page bitsim.1 from bitsim --help"
    VERBATIM)
endif()
