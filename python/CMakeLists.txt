# `import bitsim` (pybind11): built where pybind11 is installed (Debian's pybind11-dev), unless
# BITSIM_PYTHON is OFF. The module lands in <build>/python/, and cmake --install puts it where
# Debian's Python looks under the prefix (lib/python3/dist-packages).
#
# The interpreter is Debian's, whose packages (NumPy) the module needs, not the first python3 on
# PATH, which may be another (pyenv's); -DPython_EXECUTABLE=... chooses one.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)  # in FindPython mode, with the interpreter found above
endif()
# Off by default under the sanitizers: an instrumented module does not load into an interpreter
# built without them.
set(python_by_default ${pybind11_FOUND})
if(BITSIM_SANITIZE)
  set(python_by_default OFF)
endif()
option(BITSIM_PYTHON "Build the Python module (needs pybind11 and Python's headers)" ${python_by_default})
if(NOT BITSIM_PYTHON)
  return()
endif()
if(NOT Python_FOUND)
  message(FATAL_ERROR "BITSIM_PYTHON is ON but Python's headers are not found (apt-get install python3-dev)")
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "BITSIM_PYTHON is ON but pybind11 is not installed (apt-get install pybind11-dev)")
endif()

# NO_EXTRAS: no link-time optimisation, which would compile the module again at every link.
pybind11_add_module(bitsim_python NO_EXTRAS module.cpp columns.cpp python_progress.cpp)
set_target_properties(bitsim_python PROPERTIES OUTPUT_NAME bitsim LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(bitsim_python PRIVATE bitsim_commands)

set(BITSIM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where cmake --install puts the Python module, under the prefix")
install(TARGETS bitsim_python LIBRARY DESTINATION ${BITSIM_PYTHON_INSTALL_DIR})

# The interpreter the module is built for, for its tests (tests/CMakeLists.txt); where it is
# installed and the Debian packages it needs to run, for the .deb (cmake/install.cmake): that Python, whose ABI it has,
# and NumPy, whose arrays it hands out.
set(BITSIM_PYTHON_INTERPRETER ${Python_EXECUTABLE} CACHE INTERNAL "")
set(BITSIM_PYTHON_MODULE_FILE ${BITSIM_PYTHON_INSTALL_DIR}/bitsim${PYTHON_MODULE_EXTENSION} CACHE INTERNAL "")
math(EXPR next_minor "${Python_VERSION_MINOR} + 1")
set(BITSIM_PYTHON_PACKAGES
    "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), python3 (<< ${Python_VERSION_MAJOR}.${next_minor}), python3-numpy"
    CACHE INTERNAL "")
