# Fuzz targets: each reader of a file a user gives, behind libFuzzer's entry point
# (docs/design.md, "Fuzzing"). Built with BITSIM_FUZZ (clang, `fuzz` preset) they link libFuzzer
# and bench/fuzz/run.sh runs them; in the ordinary build each gets a replay main and the suite
# runs it over its corpus under corpus/<target>/.
add_library(bitsim_fuzz_input STATIC fuzz_input.cpp)
target_link_libraries(bitsim_fuzz_input PUBLIC bitsim_core)

# Every replay at once, for a build of only what the fuzz.* tests need (scripts/test-sanitize.sh).
add_custom_target(bitsim_fuzz_replays)

function(bitsim_fuzz_target name source)
  if(BITSIM_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} ${source} replay_main.cpp)
    add_test(NAME fuzz.${name} COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
    add_dependencies(bitsim_fuzz_replays fuzz_${name})
  endif()
  target_link_libraries(fuzz_${name} PRIVATE bitsim_fuzz_input)
endfunction()

bitsim_fuzz_target(config fuzz_config.cpp)
bitsim_fuzz_target(cases_csv fuzz_cases_csv.cpp)
bitsim_fuzz_target(pose_table fuzz_pose_table.cpp)
bitsim_fuzz_target(bit_file fuzz_bit_file.cpp)
target_compile_definitions(fuzz_bit_file PRIVATE BITSIM_FUZZ_BIT_MESH="${CMAKE_CURRENT_SOURCE_DIR}/bit.obj")
foreach(format stl obj ply vtk vtp)
  bitsim_fuzz_target(mesh_${format} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_mesh_${format} PRIVATE BITSIM_FUZZ_MESH_EXTENSION=".${format}")
endforeach()

