# Tests mirror the sources: tests/core/<folder>/test_<header>.cpp for core/<folder>/<header>.hpp,
# one GoogleTest binary per target.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB BITSIM_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*/test_*.cpp)
add_executable(bitsim_core_tests ${BITSIM_CORE_TESTS})
target_link_libraries(bitsim_core_tests PRIVATE bitsim_core GTest::gtest GTest::gtest_main)
target_compile_definitions(bitsim_core_tests PRIVATE
  BITSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bitsim_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Command-line tests run the real executable on real files; mesh_summary reads back what it
# wrote with the core reader and checker.
add_executable(mesh_summary tools/mesh_summary.cpp)
target_link_libraries(mesh_summary PRIVATE bitsim_core)
file(GLOB BITSIM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${BITSIM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND bash ${script} $<TARGET_FILE:bitsim> $<TARGET_FILE:mesh_summary> ${PROJECT_SOURCE_DIR})
  # A test whose tool is missing (chromium for the report page) reports itself skipped.
  set_tests_properties(cli.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS cli)
endforeach()

# `import bitsim` against the command line (python/), one test per group of test_bitsim.py, and
# the Python example of the README.
if(TARGET bitsim_python)
  set(python_groups Simulate Errors Bit Sweep Schema)  # the TestCase classes of test_bitsim.py
  set(python_tests python.example)
  foreach(group ${python_groups})
    add_test(NAME python.${group}
             COMMAND ${BITSIM_PYTHON_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_bitsim.py $<TARGET_FILE:bitsim> ${group})
    list(APPEND python_tests python.${group})
  endforeach()
  add_test(NAME python.example COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/example.sh ${BITSIM_PYTHON_INTERPRETER}
                                       ${PROJECT_SOURCE_DIR}/examples/python/cutter_graph.py ${PROJECT_SOURCE_DIR}/README.md)
  # Without NumPy (or matplotlib, for the example) a test reports itself skipped.
  set_tests_properties(${python_tests} PROPERTIES ENVIRONMENT PYTHONPATH=$<TARGET_FILE_DIR:bitsim_python>
                       LABELS python SKIP_RETURN_CODE 77)
endif()

# The voxel engine against the closed forms of docs/validation.md (coarse voxels: fast).
file(GLOB BITSIM_VOXEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voxel/test_*.cpp)
add_executable(bitsim_voxel_tests ${BITSIM_VOXEL_TESTS})
target_link_libraries(bitsim_voxel_tests PRIVATE bitsim_voxel bitsim_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(bitsim_voxel_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS voxel)

# The exact engine's geometry (CGAL) against closed forms.
file(GLOB BITSIM_BREP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/brep/test_*.cpp)
add_executable(bitsim_brep_tests ${BITSIM_BREP_TESTS})
# They include brep's internal headers, so they compile CGAL as brep does: CGAL::CGAL's definitions
# choose the exact number type (CGAL_USE_GMPXX), and without them one Epeck point would be two
# types, the test's and the library's (UBSan's vptr check caught it).
find_package(CGAL REQUIRED)
target_link_libraries(bitsim_brep_tests PRIVATE bitsim_brep bitsim_core CGAL::CGAL GTest::gtest GTest::gtest_main)
gtest_discover_tests(bitsim_brep_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS brep)

# Both engines behind the one interface, against the closed forms and against each other.
file(GLOB BITSIM_ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engines/test_*.cpp)
add_executable(bitsim_engine_tests ${BITSIM_ENGINE_TESTS})
target_link_libraries(bitsim_engine_tests PRIVATE bitsim_engines bitsim_core GTest::gtest GTest::gtest_main)
target_compile_definitions(bitsim_engine_tests PRIVATE BITSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bitsim_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS engines)

# The report page and its data against the run they come from.
file(GLOB BITSIM_REPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/test_*.cpp)
add_executable(bitsim_report_tests ${BITSIM_REPORT_TESTS})
target_link_libraries(bitsim_report_tests PRIVATE bitsim_report bitsim_engines bitsim_core GTest::gtest GTest::gtest_main)
target_compile_definitions(bitsim_report_tests PRIVATE BITSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bitsim_report_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS report)

# Each fuzz target replayed over its corpus (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
