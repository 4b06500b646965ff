# Verilator testbenches of rtl/: every module bit-exact against the hls/ C
# model, and the top-level cosimulation (docs/architecture.md, "RTL").
#
# A Verilated model is a static library of generated C++ (built without the
# project's -Werror: the code is Verilator's); a bench is a GoogleTest
# executable with the project's warnings that links one model library. One
# library per bench holds all the models (parameter sets) that bench needs, so
# Verilator's runtime is compiled once per bench.
#
# Unit benches live in testbench/unit/; each group of modules has its own
# <group>.cmake there (included below), so groups are added without editing
# this file.
option(NLCWFS_VERILATOR "Build the Verilator benches of rtl/ and nlcwfs cosim (needs Verilator)" ON)
if(NOT NLCWFS_VERILATOR)
  message(STATUS "nlcwfs: NLCWFS_VERILATOR=OFF: rtl/ benches and nlcwfs cosim are not built")
  return()
endif()
find_package(verilator 5.0 HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
if(NOT verilator_FOUND)
  message(STATUS "nlcwfs: Verilator not found: rtl/ benches and nlcwfs cosim are not built")
  return()
endif()
set(NLCWFS_HAVE_VERILATOR ON PARENT_SCOPE)

set(NLCWFS_RTL_DIR ${PROJECT_SOURCE_DIR}/rtl)
file(GLOB NLCWFS_RTL_SOURCES CONFIGURE_DEPENDS ${NLCWFS_RTL_DIR}/*.sv)
# Every model is built with assertions on (issue: sanitizers and asserts
# everywhere a check is cheap) and must pass -Wall with no waiver beyond the
# list in rtl/lint_waivers.vlt.
set(NLCWFS_VERILATOR_ARGS -Wall --assert -O3 --x-assign fast --x-initial unique)
if(EXISTS ${NLCWFS_RTL_DIR}/lint_waivers.vlt)
  list(APPEND NLCWFS_VERILATOR_ARGS ${NLCWFS_RTL_DIR}/lint_waivers.vlt)
endif()

# nlcwfs_rtl_library(LIB): an empty static library to hold Verilated models.
function(nlcwfs_rtl_library lib)
  add_library(${lib} STATIC)
  set_target_properties(${lib} PROPERTIES LINKER_LANGUAGE CXX)
  target_compile_options(${lib} PRIVATE -w)
  set_property(GLOBAL APPEND PROPERTY NLCWFS_RTL_LIBRARIES ${lib})
endfunction()

# Each model's generated files compile as one unity translation unit (what
# Verilator's own make flow does with V*__ALL.cpp): parsing verilated.h is
# most of the ~1 s each of a model's ~8 files takes, so a model drops from
# ~10 s to ~2 s of compile time. The runtime's verilated*.cpp stay separate.
# The models named in the global property NLCWFS_RTL_NO_UNITY stay one
# translation unit per generated file.
function(nlcwfs_rtl_unity lib)
  set_target_properties(${lib} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  get_property(no_unity GLOBAL PROPERTY NLCWFS_RTL_NO_UNITY)
  get_target_property(sources ${lib} SOURCES)
  foreach(src ${sources})
    if(src MATCHES "/verilated/${lib}/([^/]+)/[^/]+\\.cpp$")
      if(CMAKE_MATCH_1 IN_LIST no_unity)
        set_source_files_properties(${src} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
      else()
        set_source_files_properties(${src} PROPERTIES UNITY_GROUP ${CMAKE_MATCH_1})
      endif()
    endif()
  endforeach()
endfunction()

# nlcwfs_rtl_model(LIB PREFIX Vname TOP module [PARAMS -Gname=value ...] [TRACE]
#                  [ARGS verilator-args ...] [OPT_SLOW flags]):
# Verilates module TOP (from all of rtl/) into LIB as class PREFIX. OPT_SLOW
# goes to the compile of the generated run-once setup files (after the build
# type's -O3, so it wins).
function(nlcwfs_rtl_model lib)
  cmake_parse_arguments(M "TRACE" "PREFIX;TOP" "PARAMS;ARGS;OPT_SLOW" ${ARGN})
  set(trace "")
  if(M_TRACE)
    set(trace TRACE_FST)
  endif()
  set(opt "")
  if(M_OPT_SLOW)
    list(APPEND opt OPT_SLOW ${M_OPT_SLOW})
  endif()
  verilate(${lib} ${trace} SOURCES ${NLCWFS_RTL_SOURCES} TOP_MODULE ${M_TOP} PREFIX ${M_PREFIX}
           VERILATOR_ARGS ${NLCWFS_VERILATOR_ARGS} ${M_ARGS} ${M_PARAMS} ${opt}
           DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/verilated/${lib}/${M_PREFIX})
endfunction()

# nlcwfs_rtl_bench(EXE LIB LABEL label SOURCES ... [LIBS ...]): a GoogleTest bench.
function(nlcwfs_rtl_bench exe lib)
  cmake_parse_arguments(B "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${exe} ${B_SOURCES})
  target_link_libraries(${exe} PRIVATE ${lib} GTest::gtest GTest::gtest_main nlcwfs_warnings ${B_LIBS})
  target_include_directories(${exe} SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${exe} PROPERTIES LABELS ${B_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

# ---- the top level: one Verilated model per grid size, the cosim library ----
# Sizes: 32 (the D/r0 = 4 design, CI's cosimulation) and 128 (the default
# configuration and the paper's planes: nlcwfs cosim, the benchmark). The
# twiddle ROMs load the generator's files of that size; the transfer table and
# the pupil are written through the register block by the bench. Vtop32v is
# the N = 32 top with the GS variant units (VariantUnits, hls::VariantParams;
# the VARIANTS and RELAX registers).
set(NLCWFS_HLS_GEN ${PROJECT_BINARY_DIR}/hls/generated)
set(NLCWFS_RTL_TOPS "32:5:default_dr4:0:" "128:7:default_dr8:1:" "32:5:default_dr4:1:v")
# Tops with Lanes > 1 (issue 11): n:log2n:cfg:variants:suffix:lanes. Vtop32l4
# is the N = 32 top with 4 lanes, CI's lanes cosimulation (testbench/cosim
# rtl_n32l4.cpp); Vtop32l4v the same with the GS variant units.
set(NLCWFS_RTL_LANE_TOPS "32:5:default_dr4:0:l4:4" "32:5:default_dr4:1:l4v:4")
# The tops with the passes overlapped (OverlapPasses: docs/architecture.md,
# "Overlapped passes"): n:log2n:cfg:variants:suffix:lanes:overlap. CI's
# overlapped cosimulation at 1 and 4 lanes, with the GS variant units (so
# the tilt start's rotator pass and the relaxed replacement run overlapped
# too; a plain configuration runs on them as well).
set(NLCWFS_RTL_OVERLAP_TOPS "32:5:default_dr4:1:vo:1:1" "32:5:default_dr4:1:l4vo:4:1")
# nlcwfs_rtl_top(LIB SPEC [nlcwfs_rtl_model options]): the top of SPEC,
# n:log2n:cfg:variants[:suffix[:lanes[:overlap]]], into LIB as class Vtop<n><suffix>.
function(nlcwfs_rtl_top lib spec)
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 n)
  list(GET parts 1 log2n)
  list(GET parts 2 cfg)
  list(GET parts 3 variants)
  list(LENGTH parts len)
  set(suffix "")
  if(len GREATER 4)
    list(GET parts 4 suffix)
  endif()
  set(lanes 1)
  if(len GREATER 5)
    list(GET parts 5 lanes)
  endif()
  set(overlap 0)
  if(len GREATER 6)
    list(GET parts 6 overlap)
  endif()
  nlcwfs_rtl_model(${lib} PREFIX Vtop${n}${suffix} TOP nlcwfs_top ${ARGN}
                   PARAMS -GLog2N=${log2n} -GLanes=${lanes} "-GVariantUnits=1'b${variants}"
                          "-GOverlapPasses=1'b${overlap}" -GTwiddleFile=\"${NLCWFS_HLS_GEN}/${cfg}_twiddle.mem\"
                          -GCordicFile=\"${NLCWFS_HLS_GEN}/${cfg}_cordic.mem\")
endfunction()

nlcwfs_rtl_library(nlcwfs_rtl_tops)
add_dependencies(nlcwfs_rtl_tops nlcwfs_hls_tables)
foreach(top ${NLCWFS_RTL_TOPS})
  nlcwfs_rtl_top(nlcwfs_rtl_tops ${top} TRACE)
endforeach()

# nlcwfs_rtl_split_top(SPEC [TRACE]): the top of SPEC built for compile time
# (the lane tops, whose generated C++ grows with L): the generated functions
# split at 1,000 statements (--output-split-cfuncs), every file its own
# translation unit (no unity build) so a parallel make shares them out, and
# the run-once setup code (Verilator's "slow" files: reset, initial values)
# at -O0. docs/results.md, "The lanes in the RTL, cosimulated" and "CI
# cost", has the compile times.
function(nlcwfs_rtl_split_top spec)
  nlcwfs_rtl_top(nlcwfs_rtl_tops ${spec} ${ARGN} ARGS --output-split-cfuncs 1000 OPT_SLOW -O0)
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 n)
  list(GET parts 4 suffix)
  set_property(GLOBAL APPEND PROPERTY NLCWFS_RTL_NO_UNITY Vtop${n}${suffix})
endfunction()

# CI's 4-lane tops: built split, with their waveforms.
foreach(top ${NLCWFS_RTL_LANE_TOPS})
  nlcwfs_rtl_split_top(${top} TRACE)
endforeach()

# The overlapped tops: built split, without waveforms (CI's budget).
foreach(top ${NLCWFS_RTL_OVERLAP_TOPS})
  nlcwfs_rtl_split_top(${top})
endforeach()

# The overlapped tops at N = 128 (one and four lanes, the GS variant units as
# every N = 128 top), for nlcwfs cosim --overlap on the default
# configuration and the paper's planes (docs/results.md, "The lanes in the
# RTL, cosimulated"). Off by default: CI covers the overlap at N = 32.
option(NLCWFS_RTL_OVERLAP_128 "Also build the N = 128 RTL tops with the passes overlapped (nlcwfs cosim --overlap)" OFF)
set(NLCWFS_RTL_OVERLAP_128_TOPS "128:7:default_dr8:1:o:1:1" "128:7:default_dr8:1:l4o:4:1")
set(NLCWFS_RTL_OVERLAP_128_WRAPPERS "")
if(NLCWFS_RTL_OVERLAP_128)
  foreach(top ${NLCWFS_RTL_OVERLAP_128_TOPS})
    nlcwfs_rtl_split_top(${top})
    string(REPLACE ":" ";" parts ${top})
    list(GET parts 4 suffix)
    list(APPEND NLCWFS_RTL_OVERLAP_128_WRAPPERS cosim/rtl_n128${suffix}.cpp)
  endforeach()
endif()

# The other lane counts at N = 32 (L = 2, 8, 16, plain and with the GS
# variant units, and with the units and the passes overlapped) for testbench/cosim_all_lanes.sh, issue 11's cosimulation
# at every L (docs/results.md, "The lanes in the RTL, cosimulated"). Off by
# default: CI covers L = 1 and 4. Their generated C++ grows with L (26 MB
# at L = 16 without waveforms, its clocked functions up to 9,500 lines), and
# GCC's time grows faster than a function's size, so these tops are built
# split (nlcwfs_rtl_split_top) and without waveforms (--trace-fst would
# double the code).
option(NLCWFS_RTL_ALL_LANES "Also build the N = 32 RTL tops with 2, 8 and 16 lanes (nlcwfs cosim --lanes)" OFF)
set(NLCWFS_RTL_ALL_LANE_TOPS "32:5:default_dr4:0:l2:2" "32:5:default_dr4:1:l2v:2" "32:5:default_dr4:0:l8:8"
                             "32:5:default_dr4:1:l8v:8" "32:5:default_dr4:0:l16:16" "32:5:default_dr4:1:l16v:16"
                             "32:5:default_dr4:1:l2vo:2:1" "32:5:default_dr4:1:l8vo:8:1" "32:5:default_dr4:1:l16vo:16:1")
set(NLCWFS_RTL_ALL_LANE_WRAPPERS "")
if(NLCWFS_RTL_ALL_LANES)
  foreach(top ${NLCWFS_RTL_ALL_LANE_TOPS})
    nlcwfs_rtl_split_top(${top})
    string(REPLACE ":" ";" parts ${top})
    list(GET parts 4 suffix)
    list(APPEND NLCWFS_RTL_ALL_LANE_WRAPPERS cosim/rtl_n32${suffix}.cpp)
  endforeach()
endif()
find_package(ZLIB REQUIRED)  # FST waveforms
target_link_libraries(nlcwfs_rtl_tops PUBLIC ZLIB::ZLIB)

add_library(nlcwfs_cosim STATIC cosim/cosim.cpp cosim/rtl_n32.cpp cosim/rtl_n32v.cpp cosim/rtl_n128.cpp)
target_sources(nlcwfs_cosim PRIVATE cosim/rtl_n32l4.cpp cosim/rtl_n32l4v.cpp cosim/rtl_n32vo.cpp cosim/rtl_n32l4vo.cpp
                                    ${NLCWFS_RTL_ALL_LANE_WRAPPERS} ${NLCWFS_RTL_OVERLAP_128_WRAPPERS})
if(NLCWFS_RTL_ALL_LANES)
  target_compile_definitions(nlcwfs_cosim PRIVATE NLCWFS_RTL_ALL_LANES=1)
endif()
if(NLCWFS_RTL_OVERLAP_128)
  target_compile_definitions(nlcwfs_cosim PRIVATE NLCWFS_RTL_OVERLAP_128=1)
endif()
target_include_directories(nlcwfs_cosim PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cosim)
target_include_directories(nlcwfs_cosim SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_compile_definitions(nlcwfs_cosim PRIVATE VM_TRACE=1 VM_TRACE_FST=1)
target_link_libraries(nlcwfs_cosim PUBLIC nlcwfs_hls PRIVATE nlcwfs_rtl_tops nlcwfs_warnings)

file(GLOB NLCWFS_TB_GROUPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cmake)
foreach(group ${NLCWFS_TB_GROUPS})
  include(${group})
endforeach()

# Top-level benches: bit-exact cosimulation against the C model (label rtl)
# and the cycle counts against hls/cycles.hpp (label cycles).
foreach(bench tb_top tb_top_cycles tb_top_overlap)
  add_executable(${bench} ${CMAKE_CURRENT_SOURCE_DIR}/top/${bench}.cpp)
  target_link_libraries(${bench} PRIVATE nlcwfs_cosim GTest::gtest GTest::gtest_main nlcwfs_warnings)
  target_include_directories(${bench} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
gtest_discover_tests(tb_top PROPERTIES LABELS rtl DISCOVERY_TIMEOUT 60)
gtest_discover_tests(tb_top_cycles PROPERTIES LABELS cycles DISCOVERY_TIMEOUT 60)
gtest_discover_tests(tb_top_overlap PROPERTIES LABELS rtl DISCOVERY_TIMEOUT 60)

get_property(libs GLOBAL PROPERTY NLCWFS_RTL_LIBRARIES)
foreach(lib ${libs})
  nlcwfs_rtl_unity(${lib})
endforeach()
