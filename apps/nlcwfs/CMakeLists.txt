# The `nlcwfs` command: one file per subcommand, shared options and job code.
# nlcwfs_hls brings the fixed-point C model (reconstruct --engine fixed, compare).
file(GLOB NLCWFS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(nlcwfs ${NLCWFS_APP_SOURCES})
# Threads: signals are taken by a thread of their own (interrupt.hpp).
find_package(Threads REQUIRED)
# SQLite: the results store of nlcwfs study (study_store.hpp).
find_package(SQLite3 REQUIRED)
target_link_libraries(nlcwfs PRIVATE nlcwfs_io nlcwfs_model nlcwfs_hls CLI11::CLI11 nlohmann_json::nlohmann_json nlcwfs_warnings
                      Threads::Threads SQLite::SQLite3)
# nlcwfs cosim runs the Verilated RTL (testbench/cosim/) when Verilator was found.
if(TARGET nlcwfs_cosim)
  target_link_libraries(nlcwfs PRIVATE nlcwfs_cosim)
  target_compile_definitions(nlcwfs PRIVATE NLCWFS_HAVE_VERILATOR=1)
endif()
