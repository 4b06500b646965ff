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
// Tokens = 1 (the overlapped passes, docs/architecture.md, "Overlapped
// passes"): the reader streams token after token with no clear_i between
// passes; x_first_i marks a pass's first pixel, and each unit restarts on
// the first token of the pass as it reaches it (the SDF stages, the
// transfer multiply). step_i and mode_i are then those of the pass the
// reader is on: the transfer multiply latches the step, and the lane
// latches the mode and the plane (tail_plane_o, the amplitude memory's
// plane) when the pass's first token reaches the tail. The tail sees only
// the pass's N^2 / Lanes real tokens (the junk between passes would turn
// into nonzero words in replace mode, and write the phase memory in
// support mode), and its metric restarts with them. clear_i is then one
// cycle at a frame's start with nothing in flight. sat_odd_o: those of
// sat_cnt_o's events that belong to an odd pass of the frame, each unit
// attributing its events by its own pass parity (the FFT chains per stage).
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
  parameter bit          Tokens       = 1'b0,  // overlapped passes (above)
  parameter int unsigned Lanes        = 1,     // with Tokens: a pass is N^2 / Lanes tokens a lane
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
  input  logic                              x_first_i,
  input  logic [DataW-1:0]                  x_re_i,
  input  logic [DataW-1:0]                  x_im_i,
  // the sample entering the tail, and its address (from the sequencer)
  output logic                              tail_step_o,
  output logic [$clog2(MaxSteps)-1:0]       tail_plane_o,  // the step of the tail's pass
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
  output logic [$clog2(6*Log2N+10)-1:0]     sat_odd_o,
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

  localparam int unsigned PassLen = (1 << (2 * Log2N)) / Lanes;  // tokens of a pass, per lane
  localparam int unsigned FftSatW = $clog2(2 * Log2N + 5);
  localparam int unsigned IfftSatW = $clog2(4 * Log2N + 1);

  logic               spec_valid, mul_valid, inv_valid;
  logic [DataW-1:0]   spec_re, spec_im, mul_re, mul_im, inv_re, inv_im;
  logic [FftSatW-1:0] fft_sat;
  logic [1:0]         mul_sat, tail_sat;
  logic [IfftSatW-1:0] ifft_sat;
  logic               fft_first, mul_first, ifft_first;
  logic [FftSatW-1:0] fft_sat_odd;
  logic [IfftSatW-1:0] ifft_sat_odd;

  nlcwfs_fft_dif #(
    .Log2N      (Log2N),
    .DataW      (DataW),
    .CoefW      (CoefW),
    .FwdGrow    (FwdGrow),
    .MulLatency (MulLatency),
    .Tokens     (Tokens),
    .TwiddleFile(TwiddleFile)
  ) u_fft (
    .clk_i    (clk_i),
    .rst_ni   (rst_ni),
    .clear_i  (clear_i),
    .valid_i  (x_valid_i),
    .first_i  (x_first_i),
    .x_re_i   (x_re_i),
    .x_im_i   (x_im_i),
    .valid_o  (spec_valid),
    .first_o  (fft_first),
    .y_re_o   (spec_re),
    .y_im_o   (spec_im),
    .sat_cnt_o(fft_sat),
    .sat_odd_o(fft_sat_odd)
  );

  nlcwfs_transfer_mul #(
    .Log2N       (Log2N),
    .DataW       (DataW),
    .CoefW       (CoefW),
    .SpecInt     (SpecInt),
    .MaxSteps    (MaxSteps),
    .MulLatency  (MulLatency),
    .Tokens      (Tokens),
    .PassLen     (PassLen),
    .TransferFile(TransferFile)
  ) u_mul (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .clear_i    (clear_i),
    .step_i     (step_i),
    .valid_i    (spec_valid),
    .first_i    (fft_first),
    .x_re_i     (spec_re),
    .x_im_i     (spec_im),
    .valid_o    (mul_valid),
    .first_o    (mul_first),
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
    .Tokens     (Tokens),
    .TwiddleFile(TwiddleFile)
  ) u_ifft (
    .clk_i    (clk_i),
    .rst_ni   (rst_ni),
    .clear_i  (clear_i),
    .valid_i  (mul_valid),
    .first_i  (mul_first),
    .x_re_i   (mul_re),
    .x_im_i   (mul_im),
    .valid_o  (inv_valid),
    .first_o  (ifft_first),
    .y_re_o   (inv_re),
    .y_im_o   (inv_im),
    .sat_cnt_o(ifft_sat),
    .sat_odd_o(ifft_sat_odd)
  );


  // ---- the tail's pass: its real tokens, its mode and plane ----
  logic       tail_valid, tail_clear;
  logic [1:0] tail_mode;
  if (Tokens) begin : g_tail_tokens
    localparam int unsigned KW = $clog2(PassLen + 1);
    logic [KW-1:0]                k_q, k_x;  // real tokens of the pass taken (k_x: before this one)
    logic                         live;
    logic [1:0]                   mode_q;
    logic [$clog2(MaxSteps)-1:0]  plane_q;
    logic                         start;
    assign start = inv_valid & ifft_first;
    assign k_x   = start ? '0 : k_q;
    assign live  = start | (k_q != '0);
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        k_q     <= '0;
        mode_q  <= '0;
        plane_q <= '0;
      end else if (clear_i) begin
        k_q <= '0;
      end else begin
        if (inv_valid && live) k_q <= k_x + KW'(1) == KW'(PassLen) ? '0 : k_x + KW'(1);
        if (start) begin
          mode_q  <= mode_i;
          plane_q <= step_i;
        end
      end
    end
    assign tail_valid   = inv_valid & live;
    assign tail_clear   = clear_i | start;
    assign tail_mode    = start ? mode_i : mode_q;
    assign tail_plane_o = start ? step_i : plane_q;
  end else begin : g_tail_clear
    assign tail_valid   = inv_valid;
    assign tail_clear   = clear_i;
    assign tail_mode    = mode_i;
    assign tail_plane_o = step_i;
    logic unused_first;
    assign unused_first = ifft_first;
  end
  assign tail_step_o = tail_valid;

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
    .clear_i      (tail_clear),
    .mode_i       (tail_mode),
    .crop_lo_i    (crop_lo_i),
    .crop_hi_i    (crop_hi_i),
    .pupamp_i     (pupamp_i),
    .relax_i      (relax_i),
    .a0g_i        (a0g_i),
    .inv_gain2_i  (inv_gain2_i),
    .valid_i      (tail_valid),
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

  // Pass parity of the transfer multiply's and the tail's outputs (the
  // chains keep their own): flipped by the multiply's first_o, and by the
  // tail's first output of a pass (its outputs are the passes' real words,
  // PassLen a pass).
  localparam int unsigned OW = $clog2(PassLen);
  logic          mul_odd_q, mul_odd, tail_odd_q, tail_odd;
  logic [OW-1:0] tail_out_q;
  assign mul_odd  = mul_odd_q ^ (mul_valid & mul_first);
  assign tail_odd = tail_odd_q ^ (y_valid_o && tail_out_q == '0);
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      mul_odd_q  <= 1'b1;
      tail_odd_q <= 1'b1;
      tail_out_q <= '0;
    end else if (clear_i) begin
      mul_odd_q  <= 1'b1;  // the first pass is even
      tail_odd_q <= 1'b1;
      tail_out_q <= '0;
    end else begin
      mul_odd_q  <= mul_odd;
      tail_odd_q <= tail_odd;
      if (y_valid_o) tail_out_q <= tail_out_q == OW'(PassLen - 1) ? '0 : tail_out_q + 1'b1;
    end
  end
  assign sat_odd_o = SW'(fft_sat_odd) + (mul_odd ? SW'(mul_sat) : '0) + SW'(ifft_sat_odd) +
                     (tail_odd ? SW'(tail_sat) : '0);
endmodule
