# What `cmake --install` puts under the prefix (docs/design.md, "Installing"): the bitsim binary,
# the engine libraries as bitsim::core, bitsim::voxel, bitsim::brep, bitsim::engines with the
# headers they need under include/bitsim/, the examples under share/bitsim/, and the package
# files for find_package(bitsim).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BITSIM_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/bitsim)
set(BITSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/bitsim)

install(TARGETS bitsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS bitsim_core bitsim_voxel bitsim_brep bitsim_engines EXPORT bitsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${BITSIM_INSTALL_INCLUDEDIR})

# Public headers: all of core's, and each engine's one header without OpenVDB or CGAL in it.
install(DIRECTORY core/ DESTINATION ${BITSIM_INSTALL_INCLUDEDIR}/core FILES_MATCHING PATTERN "*.hpp")
install(FILES voxel/voxel_engine.hpp DESTINATION ${BITSIM_INSTALL_INCLUDEDIR}/voxel)
install(FILES brep/brep_engine.hpp brep/solid_check.hpp DESTINATION ${BITSIM_INSTALL_INCLUDEDIR}/brep)
install(FILES engines/engine_factory.hpp engines/solid_parts.hpp DESTINATION ${BITSIM_INSTALL_INCLUDEDIR}/engines)

install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bitsim/examples)

install(EXPORT bitsimTargets NAMESPACE bitsim:: DESTINATION ${BITSIM_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/bitsimConfig.cmake.in ${PROJECT_BINARY_DIR}/bitsimConfig.cmake
                              INSTALL_DESTINATION ${BITSIM_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bitsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bitsimConfig.cmake ${PROJECT_BINARY_DIR}/bitsimConfigVersion.cmake
        DESTINATION ${BITSIM_INSTALL_CMAKEDIR})

# The man page tools/CMakeLists.txt writes with the binary, where help2man is present.
if(BITSIM_HELP2MAN)
  install(FILES ${PROJECT_BINARY_DIR}/bitsim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# A Debian package of all of the above (scripts/package-deb.sh): `cpack -G DEB` in the build.
set(CPACK_PACKAGE_NAME bitsim)
set(CPACK_PACKAGE_VENDOR bitsim)
set(CPACK_PACKAGE_CONTACT "bitsim developers <bitsim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D PDC drill-bit simulator: cutter loads, rubbing and bit totals")
set(CPACK_PACKAGE_DESCRIPTION "bitsim moves a PDC bit through rock over a drilling motion and reports how every\n cutter removes rock and where the non-cutting parts rub the hole, on a level-set\n (OpenVDB) and an exact mesh-boolean (CGAL) engine.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES bin/bitsim)
if(TARGET bitsim_python)
  list(APPEND CPACK_STRIP_FILES ${BITSIM_PYTHON_MODULE_FILE})
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "${BITSIM_PYTHON_PACKAGES}")
endif()
include(CPack)
