# bitsim::engines — the one place that knows both geometric engines: makes the one a case names,
# for the command line, the benchmarks and the tests alike.
add_library(bitsim_engines STATIC engine_factory.cpp solid_parts.cpp)
set_target_properties(bitsim_engines PROPERTIES EXPORT_NAME engines)
target_link_libraries(bitsim_engines PUBLIC bitsim_core bitsim_brep PRIVATE bitsim_voxel)
