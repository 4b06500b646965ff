# The `nlcwfs` command: one file per subcommand (cmd_*.cpp) and main.cpp; the
# code they share (flags and their checks, jobs, engines, output) is the
# library nlcwfs_cli, which the Python module (python/) links too, so both
# refuse bad input with the same messages (docs/usage.md, "Python").
# nlcwfs_hls brings the fixed-point C model (reconstruct --engine fixed, compare).
file(GLOB NLCWFS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(NLCWFS_CMD_SOURCES ${NLCWFS_APP_SOURCES})
list(FILTER NLCWFS_CMD_SOURCES INCLUDE REGEX "/(cmd_[^/]*|main)\\.cpp$")
list(FILTER NLCWFS_APP_SOURCES EXCLUDE REGEX "/(cmd_[^/]*|main)\\.cpp$")
# The MPI study runner goes into the command only, and only with NLCWFS_MPI
# (study_mpi.hpp): the library and the Python module never link MPI.
list(FILTER NLCWFS_APP_SOURCES EXCLUDE REGEX "/study_mpi\\.cpp$")
# Threads: signals are taken by a thread of their own (interrupt.hpp).
find_package(Threads REQUIRED)
# SQLite: the results store of nlcwfs study (study_store.hpp).
find_package(SQLite3 REQUIRED)
add_library(nlcwfs_cli STATIC ${NLCWFS_APP_SOURCES})
target_link_libraries(nlcwfs_cli PUBLIC nlcwfs_io nlcwfs_model nlcwfs_hls CLI11::CLI11 nlohmann_json::nlohmann_json
                      Threads::Threads SQLite::SQLite3 PRIVATE nlcwfs_warnings)
add_executable(nlcwfs ${NLCWFS_CMD_SOURCES})
target_link_libraries(nlcwfs PRIVATE nlcwfs_cli nlcwfs_warnings)
# nlcwfs cosim runs the Verilated RTL (testbench/cosim/) when Verilator was found.
if(TARGET nlcwfs_cosim)
  target_link_libraries(nlcwfs PRIVATE nlcwfs_cosim)
  target_compile_definitions(nlcwfs PRIVATE NLCWFS_HAVE_VERILATOR=1)
endif()
if(NLCWFS_MPI)
  target_sources(nlcwfs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study_mpi.cpp)
  target_link_libraries(nlcwfs PRIVATE MPI::MPI_CXX)
  target_compile_definitions(nlcwfs PRIVATE NLCWFS_HAVE_MPI=1)
endif()
install(TARGETS nlcwfs RUNTIME DESTINATION bin)
