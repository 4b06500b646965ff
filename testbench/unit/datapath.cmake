# The FFT / transfer-multiply / IFFT datapath (rtl/nlcwfs_cmul3.sv,
# nlcwfs_sdf_dif.sv, nlcwfs_sdf_dit.sv, nlcwfs_fft_dif.sv, nlcwfs_ifft_dit.sv,
# nlcwfs_transfer_mul.sv, nlcwfs_twiddle_rom.sv, nlcwfs_round_sat_c.sv, nlcwfs_valid_pipe.sv) bit-exact
# against the C model's stage classes (hls/fft.hpp) and primitives
# (fixedpoint/complex.hpp, quantise.hpp), cycle by cycle:
#   tb_sdf_stage     single SDF stages at N = 32 (L = 16, 4, 2, 1), growing or not
#   tb_fft_chain     the forward and inverse chains at N = 32 and 128 (defaults)
#                    and N = 32 with a saturating growth schedule
#   tb_sdf_tokens    stages and chains in token mode (overlapped passes) at N = 32
#   tb_transfer_mul  nlcwfs_cmul3 alone and the transfer multiply
# The ROMs load the generator's .mem files (nlcwfs_hls_tables) at simulation
# start; the benches read the same files, and the words of twiddle_words().
set(NLCWFS_TB_GEN ${PROJECT_BINARY_DIR}/hls/generated)
set(_tw32 -GTwiddleFile=\"${NLCWFS_TB_GEN}/default_dr4_twiddle.mem\")
set(_tw128 -GTwiddleFile=\"${NLCWFS_TB_GEN}/default_dr8_twiddle.mem\")

# One model library for the three benches (Verilator's runtime compiled
# once; each model one unity translation unit: testbench/CMakeLists.txt).
nlcwfs_rtl_library(tb_datapath_models)

function(nlcwfs_datapath_bench exe lib)
  nlcwfs_rtl_bench(${exe} ${lib} LABEL rtl SOURCES ${CMAKE_CURRENT_LIST_DIR}/${exe}.cpp LIBS nlcwfs_hls_gen)
  target_compile_definitions(${exe} PRIVATE NLCWFS_TB_GEN_DIR="${NLCWFS_TB_GEN}")
  add_dependencies(${exe} nlcwfs_hls_tables)
endfunction()

# ---- single stages, N = 32 (growth bit = that stage's bit of the schedule
# named in tb_sdf_stage.cpp) ----
foreach(cfg "s0;0;1" "s2;2;1" "s2g0;2;0" "s3;3;1" "s4;4;1")
  list(GET cfg 0 tag)
  list(GET cfg 1 stage)
  list(GET cfg 2 grow)
  nlcwfs_rtl_model(tb_datapath_models PREFIX Vdif32_${tag} TOP nlcwfs_sdf_dif
                   PARAMS -GLog2N=5 -GStage=${stage} -GGrow=1'b${grow} ${_tw32})
endforeach()
foreach(cfg "s0;0;0" "s1;1;0" "s1g1;1;1" "s2;2;0" "s4;4;0")
  list(GET cfg 0 tag)
  list(GET cfg 1 stage)
  list(GET cfg 2 grow)
  nlcwfs_rtl_model(tb_datapath_models PREFIX Vdit32_${tag} TOP nlcwfs_sdf_dit
                   PARAMS -GLog2N=5 -GStage=${stage} -GGrow=1'b${grow} ${_tw32})
endforeach()
nlcwfs_datapath_bench(tb_sdf_stage tb_datapath_models)

# ---- chains: defaults at N = 32 and 128, saturating schedule at N = 32 ----
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdif32 TOP nlcwfs_fft_dif PARAMS -GLog2N=5 ${_tw32})
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdit32 TOP nlcwfs_ifft_dit PARAMS -GLog2N=5 -GInInt=6 ${_tw32})
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdif128 TOP nlcwfs_fft_dif PARAMS -GLog2N=7 ${_tw128})
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdit128 TOP nlcwfs_ifft_dit PARAMS -GLog2N=7 -GInInt=8 ${_tw128})
# hls::Params<32, 18, 18, 16, 0b00111, 0b11000>
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdif32sat TOP nlcwfs_fft_dif PARAMS -GLog2N=5 -GFwdGrow=7 ${_tw32})
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdit32sat TOP nlcwfs_ifft_dit
                 PARAMS -GLog2N=5 -GInInt=4 -GInvGrow=24 ${_tw32})
nlcwfs_datapath_bench(tb_fft_chain tb_datapath_models)

# ---- token mode (Tokens = 1, the overlapped passes): stages and chains at
# N = 32; the DIF stages 2 and 4 keep their LSB (tb_sdf_tokens.cpp: PKeep) ----
foreach(cfg "s0;0;1" "s2;2;0" "s4;4;0")
  list(GET cfg 0 tag)
  list(GET cfg 1 stage)
  list(GET cfg 2 grow)
  nlcwfs_rtl_model(tb_datapath_models PREFIX Vdif32t_${tag} TOP nlcwfs_sdf_dif
                   PARAMS -GLog2N=5 -GStage=${stage} -GGrow=1'b${grow} -GTokens=1'b1 ${_tw32})
endforeach()
foreach(stage 1 3 4)
  nlcwfs_rtl_model(tb_datapath_models PREFIX Vdit32t_s${stage} TOP nlcwfs_sdf_dit
                   PARAMS -GLog2N=5 -GStage=${stage} -GGrow=1'b0 -GTokens=1'b1 ${_tw32})
endforeach()
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdif32t TOP nlcwfs_fft_dif PARAMS -GLog2N=5 -GTokens=1'b1 ${_tw32})
nlcwfs_rtl_model(tb_datapath_models PREFIX Vdit32t TOP nlcwfs_ifft_dit
                 PARAMS -GLog2N=5 -GInInt=6 -GTokens=1'b1 ${_tw32})
nlcwfs_datapath_bench(tb_sdf_tokens tb_datapath_models)

# ---- cmul3 and the transfer multiply ----
nlcwfs_rtl_model(tb_datapath_models PREFIX Vcmul3 TOP nlcwfs_cmul3 PARAMS -GAW=19 -GBW=18)
nlcwfs_rtl_model(tb_datapath_models PREFIX Vcmul3c5 TOP nlcwfs_cmul3
                 PARAMS -GAW=18 -GBW=18 -GLatency=5 -GConjB=1'b1)
nlcwfs_rtl_model(tb_datapath_models PREFIX Vtm32 TOP nlcwfs_transfer_mul PARAMS -GLog2N=5 -GSpecInt=6)
nlcwfs_rtl_model(tb_datapath_models PREFIX Vtm32t TOP nlcwfs_transfer_mul PARAMS -GLog2N=5 -GSpecInt=6
                 -GTokens=1'b1 -GPassLen=80)
nlcwfs_rtl_model(tb_datapath_models PREFIX Vtm32f TOP nlcwfs_transfer_mul PARAMS -GLog2N=5 -GSpecInt=6
                 -GTransferFile=\"${NLCWFS_TB_GEN}/default_dr4_transfer.mem\")
nlcwfs_rtl_model(tb_datapath_models PREFIX Vtm128f TOP nlcwfs_transfer_mul PARAMS -GLog2N=7 -GSpecInt=8
                 -GTransferFile=\"${NLCWFS_TB_GEN}/default_dr8_transfer.mem\")
nlcwfs_datapath_bench(tb_transfer_mul tb_datapath_models)
