# The Python module `nlcwfs` (docs/usage.md, "Python"): pybind11 bindings of
# the command's own code (apps/nlcwfs, library nlcwfs_cli). Built when
# pybind11 and Debian's Python 3 with numpy are found, else skipped with a
# message; the rest of the build does not need them.
#   NLCWFS_PYTHON   the interpreter (default /usr/bin/python3, Debian's: its
#                   python3-numpy, python3-pytest and python3-dev match)
set(NLCWFS_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 the nlcwfs module is built for")
option(NLCWFS_BUILD_PYTHON "Build the Python module nlcwfs when pybind11 is found" ON)
if(NOT NLCWFS_BUILD_PYTHON)
  message(STATUS "nlcwfs Python module: off (NLCWFS_BUILD_PYTHON=OFF)")
  return()
endif()
if(NOT EXISTS ${NLCWFS_PYTHON})
  message(STATUS "nlcwfs Python module: skipped (no ${NLCWFS_PYTHON}; apt-get install python3-dev)")
  return()
endif()
set(Python3_EXECUTABLE ${NLCWFS_PYTHON})
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "nlcwfs Python module: skipped (no Python 3 headers for ${NLCWFS_PYTHON}; apt-get install python3-dev)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "nlcwfs Python module: skipped (pybind11 not found; apt-get install pybind11-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE NLCWFS_NUMPY_MISSING
                OUTPUT_QUIET ERROR_QUIET)
if(NLCWFS_NUMPY_MISSING)
  message(STATUS "nlcwfs Python module: skipped (${Python3_EXECUTABLE} cannot import numpy; apt-get install python3-numpy)")
  return()
endif()
message(STATUS "nlcwfs Python module: built for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# A shared module holds the static libraries' code: it must be position independent.
set_property(TARGET nlcwfs_cli nlcwfs_io nlcwfs_model nlcwfs_hls nlcwfs_hls_gen PROPERTY POSITION_INDEPENDENT_CODE ON)

file(GLOB NLCWFS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(nlcwfs_python ${NLCWFS_PYTHON_SOURCES})
set_target_properties(nlcwfs_python PROPERTIES OUTPUT_NAME nlcwfs
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(nlcwfs_python PRIVATE nlcwfs_cli nlcwfs_warnings)

# cmake --install: into the prefix's dist-packages, which Debian's Python
# reads for /usr/local (override with NLCWFS_PYTHON_INSTALL_DIR).
set(NLCWFS_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the nlcwfs module (relative: under the prefix)")
install(TARGETS nlcwfs_python LIBRARY DESTINATION ${NLCWFS_PYTHON_INSTALL_DIR})

# The pytest suite (tests/python), label python: it runs the module from the
# build tree and the built nlcwfs binary, and compares them bit for bit.
add_test(NAME python.pytest
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python NLCWFS_EXE=$<TARGET_FILE:nlcwfs>
                 PYTHONDONTWRITEBYTECODE=1
                 bash ${PROJECT_SOURCE_DIR}/scripts/pytest.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python)
set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 300)
# nlcwfs_tests_python: what the label needs (the module and the command).
add_custom_target(nlcwfs_tests_python)
add_dependencies(nlcwfs_tests_python nlcwfs_python nlcwfs)
