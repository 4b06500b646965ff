// One row/column engine of a pass (hls/pass.hpp): the forward R2SDF FFT, the
// transfer multiply by the step's 1-D factor, the inverse R2SDF FFT and the
// tail unit, one complex sample per clock, every stage one register plus its
// pipeline depth (docs/architecture.md, "Cycle schedule"; hls/cycles.hpp):
//   FFT   log2 N stages, + MulLatency for each of the log2 N - 2 with a
//         twiddle multiplier                    (rtl/nlcwfs_fft_dif.sv)
//   MUL   1 + MulLatency                        (rtl/nlcwfs_transfer_mul.sv)
//   IFFT  as the FFT                            (rtl/nlcwfs_ifft_dit.sv)
//   TAIL  kTailLatency + 1                      (rtl/nlcwfs_tail.sv)
// The reader's register (the frame buffer's read register) and the writer
// are outside, in nlcwfs_top.
//
// Formats (hls/params.hpp): input Data = fixed<DataW, 1>; Spectrum has 1 +
// (growing forward stages) integer bits; the IFFT's output holds N x, whose
// raw bits read as Data are x (the tail reads them so). The growth masks
// must give log2 N growing stages in all (1/N per pass): checked here.
module nlcwfs_lane #(
  parameter int unsigned Log2N        = 7,
  parameter int unsigned DataW        = 18,
  parameter int unsigned CoefW        = 18,
  parameter int unsigned AmpW         = DataW - 1,
  parameter int unsigned CordicIters  = 16,
  parameter int unsigned CordicGuard  = 4,
  parameter int unsigned AngleW       = 16,
  parameter int unsigned AngleGuard   = 4,
  parameter int unsigned MulLatency   = 3,
  parameter int unsigned MaxSteps     = 9,
  parameter bit          VariantUnits = 1'b0,  // the tail's GS variant units (nlcwfs_tail)
  parameter logic [31:0] FwdGrow      = 32'hffff_ffff,
  parameter logic [31:0] InvGrow      = 32'h0,
  parameter              TwiddleFile  = "",
  parameter              CordicFile   = "",
  parameter              TransferFile = ""
) (
  input  logic                              clk_i,
  input  logic                              rst_ni,
  input  logic                              clear_i,
  input  logic [$clog2(MaxSteps)-1:0]       step_i,
  input  logic [1:0]                        mode_i,
  input  logic [Log2N:0]                    crop_lo_i,
  input  logic [Log2N:0]                    crop_hi_i,
  input  logic                              pupamp_i,     // GS variants, held for a frame (nlcwfs_tail)
  input  logic [16:0]                       relax_i,
  input  logic [AmpW-1:0]                   a0g_i,
  input  logic [16:0]                       inv_gain2_i,
  // from the reader
  input  logic                              x_valid_i,
  input  logic [DataW-1:0]                  x_re_i,
  input  logic [DataW-1:0]                  x_im_i,
  // the sample entering the tail, and its address (from the sequencer)
  output logic                              tail_step_o,
  input  logic [Log2N-1:0]                  tail_row_i,
  input  logic [Log2N-1:0]                  tail_col_i,
  // the tail's memory ports (1-cycle read latency)
  output logic                              amp_re_o,
  output logic [2*Log2N-1:0]                amp_addr_o,
  input  logic [AmpW-1:0]                   amp_rdata_i,
  output logic                              pupil_re_o,
  output logic [2*Log2N-1:0]                pupil_addr_o,
  input  logic                              pupil_rdata_i,
  output logic                              phase_re_o,
  output logic [2*Log2N-1:0]                phase_raddr_o,
  input  logic [AngleW-1:0]                 phase_rdata_i,
  output logic                              phase_we_o,
  output logic [2*Log2N-1:0]                phase_waddr_o,
  output logic [AngleW-1:0]                 phase_wdata_o,
  // to the writer
  output logic                              y_valid_o,
  output logic [DataW-1:0]                  y_re_o,
  output logic [DataW-1:0]                  y_im_o,
  output logic [63:0]                       metric_o,
  output logic [$clog2(6*Log2N+10)-1:0]     sat_cnt_o,
  // transfer table writes
  input  logic                              tbl_we_i,
  input  logic [$clog2(MaxSteps)+Log2N-1:0] tbl_addr_i,
  input  logic [2*CoefW-1:0]                tbl_wdata_i
);
  // Growing stages of a mask's low log2 N bits.
  function automatic int unsigned grown(input logic [31:0] mask);
    grown = 0;
    for (int unsigned s = 0; s < Log2N; s++) grown = grown + 32'(mask[s]);
  endfunction
  localparam int unsigned FwdGrown = grown(FwdGrow);
  localparam int unsigned InvGrown = grown(InvGrow);
  localparam int unsigned SpecInt = 1 + FwdGrown;  // integer bits of Spectrum
  if (FwdGrown + InvGrown != Log2N) begin : g_bad_growth
    $error("nlcwfs_lane: FwdGrow and InvGrow must grow log2 N stages in all (scale 1/N per pass)");
  end

  localparam int unsigned FftSatW = $clog2(2 * Log2N + 5);
  localparam int unsigned IfftSatW = $clog2(4 * Log2N + 1);

  logic               spec_valid, mul_valid, inv_valid;
  logic [DataW-1:0]   spec_re, spec_im, mul_re, mul_im, inv_re, inv_im;
  logic [FftSatW-1:0] fft_sat;
  logic [1:0]         mul_sat, tail_sat;
  logic [IfftSatW-1:0] ifft_sat;

  nlcwfs_fft_dif #(
    .Log2N      (Log2N),
    .DataW      (DataW),
    .CoefW      (CoefW),
    .FwdGrow    (FwdGrow),
    .MulLatency (MulLatency),
    .TwiddleFile(TwiddleFile)
  ) u_fft (
    .clk_i    (clk_i),
    .rst_ni   (rst_ni),
    .clear_i  (clear_i),
    .valid_i  (x_valid_i),
    .x_re_i   (x_re_i),
    .x_im_i   (x_im_i),
    .valid_o  (spec_valid),
    .y_re_o   (spec_re),
    .y_im_o   (spec_im),
    .sat_cnt_o(fft_sat)
  );

  nlcwfs_transfer_mul #(
    .Log2N       (Log2N),
    .DataW       (DataW),
    .CoefW       (CoefW),
    .SpecInt     (SpecInt),
    .MaxSteps    (MaxSteps),
    .MulLatency  (MulLatency),
    .TransferFile(TransferFile)
  ) u_mul (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .clear_i    (clear_i),
    .step_i     (step_i),
    .valid_i    (spec_valid),
    .x_re_i     (spec_re),
    .x_im_i     (spec_im),
    .valid_o    (mul_valid),
    .y_re_o     (mul_re),
    .y_im_o     (mul_im),
    .sat_cnt_o  (mul_sat),
    .tbl_we_i   (tbl_we_i),
    .tbl_addr_i (tbl_addr_i),
    .tbl_wdata_i(tbl_wdata_i)
  );

  nlcwfs_ifft_dit #(
    .Log2N      (Log2N),
    .DataW      (DataW),
    .CoefW      (CoefW),
    .InInt      (SpecInt),
    .InvGrow    (InvGrow),
    .MulLatency (MulLatency),
    .TwiddleFile(TwiddleFile)
  ) u_ifft (
    .clk_i    (clk_i),
    .rst_ni   (rst_ni),
    .clear_i  (clear_i),
    .valid_i  (mul_valid),
    .x_re_i   (mul_re),
    .x_im_i   (mul_im),
    .valid_o  (inv_valid),
    .y_re_o   (inv_re),
    .y_im_o   (inv_im),
    .sat_cnt_o(ifft_sat)
  );

  assign tail_step_o = inv_valid;

  nlcwfs_tail #(
    .Log2N      (Log2N),
    .DataW      (DataW),
    .AmpW       (AmpW),
    .CordicIters(CordicIters),
    .CordicGuard(CordicGuard),
    .AngleW     (AngleW),
    .AngleGuard (AngleGuard),
    .VariantUnits(VariantUnits),
    .CordicFile (CordicFile)
  ) u_tail (
    .clk_i        (clk_i),
    .rst_ni       (rst_ni),
    .clear_i      (clear_i),
    .mode_i       (mode_i),
    .crop_lo_i    (crop_lo_i),
    .crop_hi_i    (crop_hi_i),
    .pupamp_i     (pupamp_i),
    .relax_i      (relax_i),
    .a0g_i        (a0g_i),
    .inv_gain2_i  (inv_gain2_i),
    .valid_i      (inv_valid),
    .x_re_i       (inv_re),
    .x_im_i       (inv_im),
    .row_i        (tail_row_i),
    .col_i        (tail_col_i),
    .amp_re_o     (amp_re_o),
    .amp_addr_o   (amp_addr_o),
    .amp_rdata_i  (amp_rdata_i),
    .pupil_re_o   (pupil_re_o),
    .pupil_addr_o (pupil_addr_o),
    .pupil_rdata_i(pupil_rdata_i),
    .phase_re_o   (phase_re_o),
    .phase_raddr_o(phase_raddr_o),
    .phase_rdata_i(phase_rdata_i),
    .phase_we_o   (phase_we_o),
    .phase_waddr_o(phase_waddr_o),
    .phase_wdata_o(phase_wdata_o),
    .valid_o      (y_valid_o),
    .y_re_o       (y_re_o),
    .y_im_o       (y_im_o),
    .metric_o     (metric_o),
    .sat_cnt_o    (tail_sat)
  );

  localparam int unsigned SW = $clog2(6 * Log2N + 10);
  assign sat_cnt_o = SW'(fft_sat) + SW'(mul_sat) + SW'(ifft_sat) + SW'(tail_sat);
endmodule
