# One GoogleTest executable per test file; the CTest label is the folder name
# (model, fixed, hls, vendor, cli, and mpi in an NLCWFS_MPI build; testbench/
# adds rtl and cycles).
# nlcwfs_tests_<label>: builds that label's executables (scripts/sanitize.sh
# builds three labels' in one parallel make).
function(nlcwfs_add_tests label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  add_custom_target(nlcwfs_tests_${label})
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    add_dependencies(nlcwfs_tests_${label} ${name})
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main nlcwfs_warnings ${ARGN})
    target_compile_definitions(${name} PRIVATE NLCWFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_definitions(${name} PRIVATE NLCWFS_BINARY_DIR="${PROJECT_BINARY_DIR}")
    if(label STREQUAL "cli" OR label STREQUAL "mpi")
      # The command-line tests run the real `nlcwfs` binary.
      target_compile_definitions(${name} PRIVATE NLCWFS_EXE="$<TARGET_FILE:nlcwfs>")
      add_dependencies(${name} nlcwfs)
      if(TARGET nlcwfs_cosim)
        target_compile_definitions(${name} PRIVATE NLCWFS_HAVE_VERILATOR=1)
      endif()
    endif()
    if(label STREQUAL "mpi")
      target_compile_definitions(${name} PRIVATE NLCWFS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
    endif()
    set(fixture "")
    if(name STREQUAL "test_hls_top_cxx14")
      set(fixture FIXTURES_SETUP vitis_vectors)  # its vectors feed vitis_tb_top (below)
    endif()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${fixture} DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

nlcwfs_add_tests(model nlcwfs_model)
nlcwfs_add_tests(fixed nlcwfs_fixedpoint)
# In the sanitizer build (scripts/sanitize.sh: -O1 and -fsanitize in
# CMAKE_CXX_FLAGS) the format-by-format tests compile at -O0: they are
# hundreds of template instances that run in seconds, and -O1 made
# test_fixed_full_width alone take 356 s of the job (137 s at -O0, and it
# runs in 0.3 s). The sanitizers instrument -O0 code as well; the last -O
# on the command line wins.
if(CMAKE_CXX_FLAGS MATCHES "fsanitize=")
  foreach(name test_fixed_full_width test_fixed_ties test_fixed_wide test_fixed_exhaustive_convert
               test_fixed_exhaustive_arith)
    target_compile_options(${name} PRIVATE -O0)
  endforeach()
endif()
nlcwfs_add_tests(cli nlcwfs_io nlcwfs_model)
nlcwfs_add_tests(hls nlcwfs_hls)
# The mpi label (tests/mpi/): studies under mpirun against threaded runs,
# only in a build with NLCWFS_MPI.
if(NLCWFS_MPI)
  find_package(SQLite3 REQUIRED)  # the tests read the store's rows
  nlcwfs_add_tests(mpi nlcwfs_io SQLite::SQLite3)
endif()
# The labels the sanitizer job runs, in one target.
add_custom_target(nlcwfs_tests_sanitized)
add_dependencies(nlcwfs_tests_sanitized nlcwfs_tests_fixed nlcwfs_tests_hls nlcwfs_tests_model)
# The synthesis top as a tool compiles it (C++14), against the C++17 kernel.
target_link_libraries(test_hls_top_cxx14 PRIVATE nlcwfs_hls_top)

# The Vitis C simulation bench (hls/vitis/tb_top.cpp), run here against the
# same C++14 top on the vectors test_hls_top_cxx14 writes.
add_executable(vitis_tb_top ${PROJECT_SOURCE_DIR}/hls/vitis/tb_top.cpp)
set_target_properties(vitis_tb_top PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(vitis_tb_top PRIVATE -pedantic-errors)
target_compile_definitions(vitis_tb_top PRIVATE NLCWFS_VITIS_VECTORS="${PROJECT_BINARY_DIR}/hls/vitis")
target_link_libraries(vitis_tb_top PRIVATE nlcwfs_hls_top nlcwfs_fixedpoint nlcwfs_warnings)
add_dependencies(nlcwfs_tests_hls vitis_tb_top)
add_test(NAME vitis_tb_top COMMAND vitis_tb_top)
set_tests_properties(vitis_tb_top PROPERTIES LABELS hls FIXTURES_REQUIRED vitis_vectors)

# The vendor label: the project's types against the vendor's ap_fixed.h, bit
# for bit (built when AP_TYPES_INCLUDE_DIR is given; tests/vendor/).
if(TARGET nlcwfs_fixedpoint_vendor AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vendor/CMakeLists.txt)
  add_subdirectory(vendor)
endif()

# Past the widest format the compile must stop, naming the width (docs/
# numerics.md, "Types"): compile a 200-bit format and look for the name.
add_test(NAME FixedWidthLimit.CompileErrorNamesTheWidth
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixed/compile_fail/too_wide.cpp)
set_tests_properties(FixedWidthLimit.CompileErrorNamesTheWidth PROPERTIES LABELS fixed
                     PASS_REGULAR_EXPRESSION "FormatWidthCheck<200, true>.*\n.*static assertion failed: fixed-point width too large")
