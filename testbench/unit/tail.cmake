# The tail and load units of rtl/ against the C model, bit for bit:
#   tb_tail      nlcwfs_tail (CORDIC vectoring / rotation / angle, metric;
#                with and without the GS variant units) against
#                hls::tail_unit (hls/tail.hpp)
#   tb_sqrt_amp  nlcwfs_sqrt_amp against fx::fixed_sqrt_gain (every word)
#   tb_a0        nlcwfs_a0 against the a0 lines of hls/reconstruct.hpp
# The tail's angle ROM loads a generated <cfg>_cordic.mem ($readmemh, path
# baked in at verilate time): the build's default_dr8 table for 16
# iterations, and one made by tb_cordic_mem_gen (the same generator
# functions) for 12.
set(NLCWFS_TB_MEM_DIR ${CMAKE_CURRENT_BINARY_DIR}/mem)
set(NLCWFS_TB_CORDIC16 ${PROJECT_BINARY_DIR}/hls/generated/default_dr8_cordic.mem)
set(NLCWFS_TB_CORDIC12 ${NLCWFS_TB_MEM_DIR}/tb_i12_cordic.mem)
add_executable(tb_cordic_mem_gen ${CMAKE_CURRENT_LIST_DIR}/tb_cordic_mem_gen.cpp)
target_link_libraries(tb_cordic_mem_gen PRIVATE nlcwfs_hls_gen nlcwfs_warnings)
add_custom_command(
  OUTPUT ${NLCWFS_TB_CORDIC12}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${NLCWFS_TB_MEM_DIR}
  COMMAND tb_cordic_mem_gen ${NLCWFS_TB_MEM_DIR} tb_i12 12
  DEPENDS tb_cordic_mem_gen
  COMMENT "Generating the 12-iteration CORDIC table for tb_tail"
  VERBATIM)
add_custom_target(tb_tail_tables DEPENDS ${NLCWFS_TB_CORDIC12})

# Default parameter set (hls::Params<128>) and a narrow one that the bench
# sweeps exhaustively (hls::Params<32, 10, 10, 12>: every 10-bit input pair).
nlcwfs_rtl_library(tb_tail_models)
nlcwfs_rtl_model(tb_tail_models PREFIX Vtail_d18_i16 TOP nlcwfs_tail
                 PARAMS "-GCordicFile=\"${NLCWFS_TB_CORDIC16}\"")
# The default set with the GS variant units (hls::VariantParams<128>).
nlcwfs_rtl_model(tb_tail_models PREFIX Vtail_v_d18_i16 TOP nlcwfs_tail
                 PARAMS "-GVariantUnits=1'b1" "-GCordicFile=\"${NLCWFS_TB_CORDIC16}\"")
nlcwfs_rtl_model(tb_tail_models PREFIX Vtail_d10_i12 TOP nlcwfs_tail
                 PARAMS -GLog2N=5 -GDataW=10 -GAmpW=9 -GCordicIters=12 "-GCordicFile=\"${NLCWFS_TB_CORDIC12}\"")
nlcwfs_rtl_bench(tb_tail tb_tail_models LABEL rtl SOURCES ${CMAKE_CURRENT_LIST_DIR}/tb_tail.cpp
                 LIBS nlcwfs_fixedpoint)
add_dependencies(tb_tail nlcwfs_hls_tables tb_tail_tables)

nlcwfs_rtl_library(tb_sqrt_amp_models)
nlcwfs_rtl_model(tb_sqrt_amp_models PREFIX Vsqrt_amp TOP nlcwfs_sqrt_amp)
nlcwfs_rtl_model(tb_sqrt_amp_models PREFIX Vsqrt_amp_a12 TOP nlcwfs_sqrt_amp
                 PARAMS -GAmpW=12 -GSqrtGuard=3 -GGainW=16 -GMulLatency=4)
nlcwfs_rtl_bench(tb_sqrt_amp tb_sqrt_amp_models LABEL rtl SOURCES ${CMAKE_CURRENT_LIST_DIR}/tb_sqrt_amp.cpp
                 LIBS nlcwfs_fixedpoint)

nlcwfs_rtl_library(tb_a0_models)
nlcwfs_rtl_model(tb_a0_models PREFIX Va0 TOP nlcwfs_a0)
nlcwfs_rtl_model(tb_a0_models PREFIX Va0_a21 TOP nlcwfs_a0 PARAMS -GAmpW=21)
nlcwfs_rtl_bench(tb_a0 tb_a0_models LABEL rtl SOURCES ${CMAKE_CURRENT_LIST_DIR}/tb_a0.cpp
                 LIBS nlcwfs_fixedpoint)
