// The GS reconstruction loop in hardware: the RTL twin of the C model's
// hls::reconstruct<P> (hls/reconstruct.hpp), bit for bit in every output word,
// the iteration count and the status word, and cycle for cycle with
// hls/cycles.hpp when no stream stalls (testbench/ proves both).
//
//   s_axis   detector words in, Lanes x 16 bits a beat (word k in bits
//            [16k +: 16], consecutive columns of one row), TLAST on every
//            plane's last beat
//   m_axis   the pupil phase out, 16-bit turns, Lanes words a beat likewise,
//            TLAST on the frame's last beat
//   reg_*    the register block (rtl/nlcwfs_regs.sv: configuration, start,
//            status, cycle counters, transfer-table and pupil writes)
//   start_i  a start pulse besides the CTRL register's; busy_o, done_o (one
//            cycle), status_o (the last frame's status word)
//   metric_* the convergence metric at the end of every loop (a monitor: no
//            backpressure)
//
// Structure (docs/architecture.md, "RTL"): frame control, load (square root),
// start amplitude, pass sequencer, Lanes row/column engines (FFT, transfer
// multiply, IFFT, tail), the frame buffer (banked by (r + c) mod Lanes), the
// amplitude, previous-phase and pupil memories, unload, saturation counter.
// Lanes (1, 2, 4, 8, 16; hls::Params::kLanes): Lanes engines in lock step,
// lane i on lines i, i + Lanes, ... (rtl/nlcwfs_pass_seq.sv); the frame
// buffer, the amplitude and the previous-phase memories banked by
// (r + c) mod Lanes (rtl/nlcwfs_banked_ram.sv), so each lane reads and writes
// its own bank every cycle; the pupil mask replicated per lane (a read-only
// table of N^2 bits); Lanes words a beat in and out; the metric and the
// saturation events summed over the lanes (docs/architecture.md, "Lanes").
//
// Tables: the twiddle and CORDIC ROMs load the generator's .mem files
// (TwiddleFile, CordicFile; hls/gen/); the transfer table and the pupil mask
// are RAMs written through the register block, with the generator's files as
// optional initial contents (TransferFile, PupilFile).
//
// VariantUnits: the GS variant units of issue 9 (hls::Params::kVariantUnits):
// the relaxed replacement and the pupil-amplitude reset in the tail
// (rtl/nlcwfs_tail.sv, registers RELAX and VARIANTS), a0 / K_n after the
// start amplitude (rtl/nlcwfs_a0_gain.sv), and the tilt start: the load's
// moment sums, the slope unit (rtl/nlcwfs_tilt_slope.sv) and a rotator per
// lane in the frame's first pass (rtl/nlcwfs_tilt_rotator.sv; VARIANTS bit 1,
// TILT_W). They add 8 cycles to every pass and 19 to the load whether a
// frame uses them or not (the tilt start, when on, 2 P (Log2N + 18) to the
// load and CordicIters + 4 to the first pass); without them a frame that
// asks for a variant is a bad configuration. On by default: the default
// method uses them (docs/results.md, "What became default, and what did not").
//
// OverlapPasses (hls::Params::kOverlapPasses; docs/architecture.md,
// "Overlapped passes"): the passes follow each other after G junk tokens
// (hls::CycleModel::gap(), Gap below) instead of after the last write: the
// datapath units run in token mode (rtl/nlcwfs_lane.sv), the reader streams
// through the frame's passes (rtl/nlcwfs_pass_seq.sv), the frame control
// runs the reader a pass ahead of the writer (rtl/nlcwfs_frame_ctrl.sv), and
// the saturation events of the passes in flight are summed per pass parity
// and counted when the pass's last word is written, so that the pass a
// stopping frame drops takes its events with it. Off by default.
module nlcwfs_top #(
  parameter int unsigned Log2N        = 7,
  parameter int unsigned MaxPlanes    = 8,
  parameter int unsigned DataW        = 18,
  parameter int unsigned CoefW        = 18,
  parameter int unsigned CordicIters  = 16,
  parameter int unsigned Lanes        = 1,
  parameter int unsigned CordicGuard  = 4,
  parameter int unsigned AngleGuard   = 4,
  parameter int unsigned SqrtGuard    = 2,
  parameter int unsigned GainW        = 18,
  parameter int unsigned MulLatency   = 3,
  parameter bit          VariantUnits = 1'b1,
  parameter bit          OverlapPasses = 1'b0,
  parameter logic [31:0] FwdGrow      = 32'hffff_ffff,
  parameter logic [31:0] InvGrow      = 32'h0,
  parameter              TwiddleFile  = "",
  parameter              CordicFile   = "",
  parameter              TransferFile = "",
  parameter              PupilFile    = ""
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        s_axis_tvalid_i,
  output logic        s_axis_tready_o,
  input  logic [16*Lanes-1:0] s_axis_tdata_i,
  input  logic        s_axis_tlast_i,
  output logic        m_axis_tvalid_o,
  input  logic        m_axis_tready_i,
  output logic [16*Lanes-1:0] m_axis_tdata_o,
  output logic        m_axis_tlast_o,
  input  logic        reg_we_i,
  input  logic [7:0]  reg_addr_i,
  input  logic [31:0] reg_wdata_i,
  output logic [31:0] reg_rdata_o,
  input  logic        start_i,
  output logic        busy_o,
  output logic        done_o,
  output logic [63:0] status_o,
  output logic        metric_valid_o,
  output logic [63:0] metric_o
);
  localparam int unsigned N = 1 << Log2N;
  localparam int unsigned AmpW = DataW - 1;  // hls/params.hpp Wa
  localparam int unsigned AngleW = 16;       // the 16-bit phase word
  localparam int unsigned MaxSteps = MaxPlanes + 1;
  localparam int unsigned SW = $clog2(MaxSteps);
  localparam int unsigned PW = $clog2(MaxPlanes);
  localparam int unsigned LaneSatW = $clog2(6 * Log2N + 10);

  localparam int unsigned Log2L = $clog2(Lanes);

  // The cycle schedule (hls/cycles.hpp): d, a pixel's clocks from its read
  // to its write, and G, the junk tokens between passes when overlapped.
  localparam int unsigned TailLatency = 2 * CordicIters + 3 + (VariantUnits ? 8 : 0);  // hls kTailLatency
  localparam int unsigned TiltIters = CordicIters / 2 >= 1 ? CordicIters / 2 : 1;          // hls kTiltIters
  localparam int unsigned TiltLatency = TiltIters + 4;  // hls kTiltLatency (the rotators, rtl/nlcwfs_tilt_rotator.sv)
  localparam int unsigned Fill = 2 * (N - 1) + 2 * Log2N + 3 + MulLatency + 2 * (Log2N - 2) * MulLatency +
                                 TailLatency;
  localparam int unsigned Corner = Fill - 2 * (N - 1) + 2 * (Lanes - 1);
  localparam int unsigned Gap = Corner > N / 2 ? Corner : N / 2;
  if (Lanes != 1 && Lanes != 2 && Lanes != 4 && Lanes != 8 && Lanes != 16) begin : g_lanes
    $error("nlcwfs_top: Lanes = %0d: allowed 1, 2, 4, 8, 16", Lanes);
  end

  // ---- the 1/K_n and 1/K_n^2 words: the CORDIC file's last two ----
  logic [GainW-1:0] gain;
  logic [16:0]      inv_gain2;
  if (CordicFile != "") begin : g_gain
    logic [AngleW+AngleGuard-1:0] cordic_words [CordicIters+2];
    initial begin
      $readmemh(CordicFile, cordic_words);
    end
    assign gain      = cordic_words[CordicIters][GainW-1:0];
    assign inv_gain2 = cordic_words[CordicIters+1][16:0];
  end else begin : g_nogain
    assign gain      = '0;
    assign inv_gain2 = '0;
  end

  // ---- register block and frame control ----
  logic        reg_start;
  logic [31:0] r_planes, r_max_iter, r_crop_lo, r_crop_hi, r_n_pupil;
  logic [63:0] r_tol, r_inv;
  logic [31:0] r_variants, r_relax, r_relax_escape, r_escape_shift;
  logic [8*64-1:0] r_tilt_w;
  logic        tbl_we, pupil_we;
  logic [SW+Log2N-1:0] tbl_addr;
  logic [2*CoefW-1:0]  tbl_wdata;
  logic [Log2N-1:0]    pupil_wrow;
  logic [N-1:0]        pupil_wdata;
  logic [31:0] cyc_load, cyc_pass_last, cyc_pass_min, cyc_pass_max, cyc_iter_last, cyc_unload, passes;
  logic [63:0] cyc_frame;

  logic [SW-1:0]   planes;
  logic [Log2N:0]  crop_lo, crop_hi;
  logic [40:0]     inv_npupil;
  logic            pupamp;
  logic [16:0]     relax;
  logic            tilt_on;
  logic [MaxPlanes*39-1:0] tilt_w;  // TILT_W's low 39 bits (the frame control checks the rest)
  logic            start_ready;  // the passes may start: a0 (and a0 / K_n, and the tilt's slopes) done
  logic            frame_start, load_active, load_done, load_short, load_long, drain_active, drain_last;
  logic            a0_start, a0_done, pass_start, pass_columns, pass_from_init, pass_last, unload_active;
  logic            unload_done;
  logic [SW-1:0]   pass_step;
  logic [1:0]      pass_mode;
  logic [63:0]     metric;
  logic [31:0]     sat_count;
  logic            sat_sticky;

  nlcwfs_regs #(
    .Log2N   (Log2N),
    .CoefW   (CoefW),
    .MaxSteps(MaxSteps)
  ) u_regs (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .we_i           (reg_we_i),
    .addr_i         (reg_addr_i),
    .wdata_i        (reg_wdata_i),
    .rdata_o        (reg_rdata_o),
    .start_o        (reg_start),
    .planes_o       (r_planes),
    .max_iter_o     (r_max_iter),
    .crop_lo_o      (r_crop_lo),
    .crop_hi_o      (r_crop_hi),
    .n_pupil_o      (r_n_pupil),
    .tol_sq_n_o     (r_tol),
    .inv_npupil_o   (r_inv),
    .variants_o     (r_variants),
    .relax_o        (r_relax),
    .relax_escape_o (r_relax_escape),
    .escape_shift_o (r_escape_shift),
    .tilt_w_o       (r_tilt_w),
    .busy_i         (busy_o),
    .done_i         (done_o),
    .status_i       (status_o),
    .metric_valid_i (metric_valid_o),
    .metric_i       (metric),
    .cyc_load_i     (cyc_load),
    .cyc_pass_last_i(cyc_pass_last),
    .cyc_pass_min_i (cyc_pass_min),
    .cyc_pass_max_i (cyc_pass_max),
    .cyc_iter_last_i(cyc_iter_last),
    .cyc_unload_i   (cyc_unload),
    .cyc_frame_i    (cyc_frame),
    .passes_i       (passes),
    .tbl_we_o       (tbl_we),
    .tbl_addr_o     (tbl_addr),
    .tbl_wdata_o    (tbl_wdata),
    .pupil_we_o     (pupil_we),
    .pupil_row_o    (pupil_wrow),
    .pupil_wdata_o  (pupil_wdata)
  );

  logic        pass_run, gap_done;
  logic [15:0] gap_len;
  nlcwfs_frame_ctrl #(
    .Log2N       (Log2N),
    .MaxPlanes   (MaxPlanes),
    .VariantUnits(VariantUnits),
    .Overlap     (OverlapPasses),
    .Gap         (Gap),
    .TiltLatency (TiltLatency)
  ) u_ctrl (
    .clk_i           (clk_i),
    .rst_ni          (rst_ni),
    .start_i         (start_i | reg_start),
    .planes_i        (r_planes),
    .max_iter_i      (r_max_iter),
    .crop_lo_i       (r_crop_lo),
    .crop_hi_i       (r_crop_hi),
    .n_pupil_i       (r_n_pupil),
    .tol_sq_n_i      (r_tol),
    .inv_npupil_i    (r_inv),
    .variants_i      (r_variants),
    .relax_i         (r_relax),
    .relax_escape_i  (r_relax_escape),
    .escape_shift_i  (r_escape_shift),
    .tilt_w_i        (r_tilt_w),
    .tilt_o          (tilt_on),
    .planes_o        (planes),
    .crop_lo_o       (crop_lo),
    .crop_hi_o       (crop_hi),
    .inv_npupil_o    (inv_npupil),
    .pupamp_o        (pupamp),
    .relax_o         (relax),
    .frame_start_o   (frame_start),
    .load_active_o   (load_active),
    .load_done_i     (load_done),
    .load_short_i    (load_short),
    .load_long_i     (load_long),
    .drain_active_o  (drain_active),
    .drain_last_i    (drain_last),
    .a0_start_o      (a0_start),
    .a0_done_i       (start_ready),
    .pass_start_o    (pass_start),
    .pass_columns_o  (pass_columns),
    .pass_step_o     (pass_step),
    .pass_mode_o     (pass_mode),
    .pass_from_init_o(pass_from_init),
    .pass_last_i     (pass_last),
    .pass_run_o      (pass_run),
    .gap_len_o       (gap_len),
    .gap_done_i      (gap_done),
    .metric_i        (metric),
    .metric_valid_o  (metric_valid_o),
    .unload_active_o (unload_active),
    .unload_done_i   (unload_done),
    .sat_count_i     (sat_count),
    .sat_sticky_i    (sat_sticky),
    .busy_o          (busy_o),
    .done_o          (done_o),
    .status_o        (status_o),
    .cyc_load_o      (cyc_load),
    .cyc_pass_last_o (cyc_pass_last),
    .cyc_pass_min_o  (cyc_pass_min),
    .cyc_pass_max_o  (cyc_pass_max),
    .cyc_iter_last_o (cyc_iter_last),
    .cyc_unload_o    (cyc_unload),
    .cyc_frame_o     (cyc_frame),
    .passes_o        (passes)
  );
  assign metric_o = metric;

  // ---- load and start amplitude ----
  logic                   load_tready, amp_we, load_phase_we;
  logic [$clog2(Lanes+1)-1:0] load_sat;
  logic [PW-1:0]          amp_wplane;
  logic [Lanes*Log2N-1:0] amp_wrow, amp_wcol, load_phase_wrow, load_phase_wcol;
  logic [Lanes*AmpW-1:0]  amp_wdata;
  logic [35:0]          sum;
  localparam int unsigned TiltSumW = 2 * Log2N + 16;
  localparam int unsigned TiltMomW = 3 * Log2N + 16;
  logic [PW-1:0]       tilt_plane;
  logic [TiltSumW-1:0] tilt_s;
  logic [TiltMomW-1:0] tilt_x, tilt_y;
  for (genvar p = 0; p < MaxPlanes; p++) begin : g_tilt_w
    assign tilt_w[39*p+:39] = r_tilt_w[64*p+:39];
  end
  logic [AmpW-1:0]      a0;
  logic [1:0]           a0_sat;

  nlcwfs_load #(
    .Log2N     (Log2N),
    .MaxPlanes (MaxPlanes),
    .AmpW      (AmpW),
    .SqrtGuard (SqrtGuard),
    .GainW     (GainW),
    .MulLatency(MulLatency),
    .Lanes     (Lanes),
    .Tilt      (VariantUnits),
    .SumW      (TiltSumW),
    .MomW      (TiltMomW)
  ) u_load (
    .clk_i        (clk_i),
    .rst_ni       (rst_ni),
    .clear_i      (frame_start),
    .active_i     (load_active),
    .planes_i     (planes),
    .crop_lo_i    (crop_lo),
    .crop_hi_i    (crop_hi),
    .gain_i       (gain),
    .s_tvalid_i   (s_axis_tvalid_i),
    .s_tready_o   (load_tready),
    .s_tdata_i    (s_axis_tdata_i),
    .s_tlast_i    (s_axis_tlast_i),
    .amp_we_o     (amp_we),
    .amp_wplane_o (amp_wplane),
    .amp_wrow_o   (amp_wrow),
    .amp_wcol_o   (amp_wcol),
    .amp_wdata_o  (amp_wdata),
    .phase_we_o   (load_phase_we),
    .phase_wrow_o (load_phase_wrow),
    .phase_wcol_o (load_phase_wcol),
    .sum_o        (sum),
    .tilt_plane_i (tilt_plane),
    .tilt_s_o     (tilt_s),
    .tilt_x_o     (tilt_x),
    .tilt_y_o     (tilt_y),
    .sat_o        (load_sat),
    .done_o       (load_done),
    .short_o      (load_short),
    .long_o       (load_long)
  );
  // A long plane is drained up to its TLAST; the words are dropped.
  assign s_axis_tready_o = load_tready | drain_active;
  assign drain_last      = drain_active && s_axis_tvalid_i && s_axis_tlast_i;

  nlcwfs_a0 #(
    .AmpW(AmpW)
  ) u_a0 (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .start_i     (a0_start),
    .sum_i       (sum),
    .inv_npupil_i(inv_npupil),
    .done_o      (a0_done),
    .a0_o        (a0),
    .sat_cnt_o   (a0_sat)
  );

  // a0 / K_n for the pupil-amplitude reset; the passes wait for it.
  logic            a0_ready;  // the start amplitude (and a0 / K_n) is done
  logic [AmpW-1:0] a0g;
  logic            a0g_sat, a0g_done;
  if (VariantUnits) begin : g_a0_gain
    nlcwfs_a0_gain #(
      .AmpW (AmpW),
      .GainW(GainW)
    ) u_a0_gain (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .start_i(a0_done),
      .a0_i   (a0),
      .gain_i (gain),
      .done_o (a0g_done),
      .a0g_o  (a0g),
      .sat_o  (a0g_sat)
    );
    assign a0_ready = a0g_done;
  end else begin : g_no_a0_gain
    assign a0g      = '0;
    assign a0g_sat  = 1'b0;
    assign a0g_done = 1'b0;
    assign a0_ready = a0_done;
  end

  // The tilt start's slopes after a0 / K_n; the passes wait for them.
  logic [31:0] tilt_gx, tilt_gy;
  if (VariantUnits) begin : g_tilt_slope
    logic tilt_done;
    nlcwfs_tilt_slope #(
      .Log2N    (Log2N),
      .MaxPlanes(MaxPlanes),
      .SumW     (TiltSumW),
      .MomW     (TiltMomW),
      .WeightW  (39)
    ) u_tilt_slope (
      .clk_i   (clk_i),
      .rst_ni  (rst_ni),
      .start_i (a0_ready && tilt_on),
      .planes_i(planes),
      .plane_o (tilt_plane),
      .s_i     (tilt_s),
      .x_i     (tilt_x),
      .y_i     (tilt_y),
      .w_i     (tilt_w),
      .done_o  (tilt_done),
      .gx_o    (tilt_gx),
      .gy_o    (tilt_gy)
    );
    assign start_ready = tilt_on ? tilt_done : a0_ready;
  end else begin : g_no_tilt_slope
    assign tilt_gx     = '0;
    assign tilt_gy     = '0;
    assign start_ready = a0_ready;
    assign tilt_plane  = '0;
    logic unused_tilt;
    assign unused_tilt = ^{tilt_on, tilt_w, tilt_s, tilt_x, tilt_y};
  end

  // ---- pass sequencer ----
  logic                        rd_valid, rd_pixel, tail_step, y_valid;
  logic [Lanes*Log2N-1:0]      rd_row, rd_col, tail_row, tail_col, wr_row, wr_col;

  nlcwfs_pass_seq #(
    .Log2N (Log2N),
    .Lanes (Lanes),
    .Tokens(OverlapPasses)
  ) u_seq (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .start_i    (pass_start),
    .columns_i  (pass_columns),
    .clear_i    (a0_start),
    .run_i      (pass_run),
    .gap_len_i  (gap_len),
    .gap_done_o (gap_done),
    .rd_valid_o (rd_valid),
    .rd_pixel_o (rd_pixel),
    .rd_row_o   (rd_row),
    .rd_col_o   (rd_col),
    .tail_step_i(tail_step),
    .tail_row_o (tail_row),
    .tail_col_o (tail_col),
    .write_i    (y_valid),
    .wr_row_o   (wr_row),
    .wr_col_o   (wr_col),
    .last_o     (pass_last)
  );

  // ---- reader: the frame buffer, or a0 on the pupil in the frame's first pass ----
  logic [Lanes*2*DataW-1:0] fb_rdata, fb_wdata;
  logic                     tok_q, pix_q, first_q, rot_pix_q;
  logic                     fb_we;
  logic                     rotating;  // the reader's pass is the tilt start's rotator pass
  // Overlapped, the pass a stopping frame drops writes nothing (its words
  // still drain through the lanes after PASS).
  assign fb_we = y_valid && (!OverlapPasses || pass_run);
  logic [Lanes-1:0]         pupil_bit;
  logic [Lanes*DataW-1:0]   x_re, x_im, y_re, y_im;

  nlcwfs_frame_buffer #(
    .Log2N(Log2N),
    .DataW(DataW),
    .Lanes(Lanes)
  ) u_frame (
    .clk_i  (clk_i),
    .re_i   (rd_pixel && !pass_from_init),
    .rrow_i (rd_row),
    .rcol_i (rd_col),
    .rdata_o(fb_rdata),
    .we_i   (fb_we),
    .wrow_i (wr_row),
    .wcol_i (wr_col),
    .wdata_i(fb_wdata)
  );

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      tok_q     <= 1'b0;
      pix_q     <= 1'b0;
      first_q   <= 1'b0;
      rot_pix_q <= 1'b0;
    end else begin
      tok_q     <= rd_valid;
      pix_q     <= rd_pixel;
      first_q   <= pass_start;
      rot_pix_q <= rotating && rd_pixel;
    end
  end

  // The first pass with the tilt start reads through the rotators: every
  // token (flush ones too) reaches the lanes CordicIters + 4 cycles later
  // (hls::Params::kTiltLatency).
  logic                   lane_valid;
  logic [Lanes-1:0]       rot_valid;
  logic [Lanes*DataW-1:0] rot_re, rot_im;
  logic [Lanes*2-1:0]     rot_sat;
  logic [Lanes*Log2N-1:0] rd_col_q;  // the column of the data cycle's pixel
  always_ff @(posedge clk_i) rd_col_q <= rd_col;
  assign rotating   = VariantUnits && tilt_on && pass_from_init;
  // Overlapped, only the rotator pass's pixels go through the rotators; the
  // junk after them goes straight to the lanes, except while the rotators
  // drain (as the C model: hls/pass.hpp, the reader). Each pass's first
  // token is tagged (first_q), through the rotators by a pipe beside them.
  logic lane_first, rot_first;
  if (OverlapPasses) begin : g_tokens_in
    logic [TiltLatency-1:0] rot_first_q;
    nlcwfs_valid_pipe #(.Depth(TiltLatency)) u_rot_first (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(rot_pix_q && first_q),
      .valid_o(rot_first_q)
    );
    assign rot_first  = rot_first_q[TiltLatency-1];
    assign lane_valid = rot_valid[0] | (tok_q & ~rot_pix_q);  // lock step: lane 0's stands for all
    assign lane_first = rot_valid[0] ? rot_first : first_q & ~rot_pix_q;
  end else begin : g_flush_in
    assign rot_first  = 1'b0;
    assign lane_valid = rotating ? rot_valid[0] : tok_q;  // lock step: lane 0's stands for all
    assign lane_first = 1'b0;
    logic unused_first;
    assign unused_first = ^{first_q, rot_pix_q, rot_first};
  end
  logic lane_rot;  // the lanes take the rotators' words
  assign lane_rot = OverlapPasses ? rot_valid[0] : rotating;
  logic unused_rot_valid;
  assign unused_rot_valid = ^rot_valid;
  if (!VariantUnits) begin : g_no_rotators
    logic unused_tilt_path;
    assign unused_tilt_path = ^{tilt_gx, tilt_gy, rd_col_q};
  end

  // ---- the engines, one per lane, in lock step ----
  logic [Lanes-1:0]          amp_re_l, pupil_re_l, phase_re_l, phase_we_l, tail_step_l, y_valid_l;
  logic [Lanes*2*Log2N-1:0]  amp_raddr_l, pupil_addr_l, phase_raddr_l, phase_waddr_l;
  logic [Lanes*AmpW-1:0]     amp_rdata;
  logic [Lanes*AngleW-1:0]   phase_rdata, phase_wdata_l;
  logic [Lanes*64-1:0]       metric_l;
  logic [Lanes*LaneSatW-1:0] lane_sat_l, lane_sat_odd_l;
  logic [Lanes*SW-1:0]       tail_plane_l;
  // (row, column) of each lane's tail accesses, for the banked memories.
  logic [Lanes*Log2N-1:0]    amp_rrow, amp_rcol, tph_rrow, tph_rcol, tph_wrow, tph_wcol;

  for (genvar i = 0; i < Lanes; i++) begin : g_lane
    localparam int unsigned D = i * DataW;
    // a0 (ufixed<AmpW, 0>) as Data (fixed<DataW, 1>): the same LSB, one more bit.
    assign x_re[D+:DataW] = lane_rot ? rot_re[D+:DataW] : !pix_q ? '0 :
                            pass_from_init ? (pupil_bit[i] ? {1'b0, a0} : '0) : fb_rdata[2*D+:DataW];
    assign x_im[D+:DataW] = lane_rot ? rot_im[D+:DataW] : !pix_q || pass_from_init ? '0 :
                            fb_rdata[2*D+DataW+:DataW];
    if (VariantUnits) begin : g_rotator
      nlcwfs_tilt_rotator #(
        .Log2N      (Log2N),
        .Lanes      (Lanes),
        .Lane       (i),
        .DataW      (DataW),
        .AmpW       (AmpW),
        .CordicIters(CordicIters),
        .CordicGuard(CordicGuard),
        .AngleW     (AngleW),
        .AngleGuard (AngleGuard),
        .CordicFile (CordicFile)
      ) u_rotator (
        .clk_i  (clk_i),
        .rst_ni (rst_ni),
        .clear_i(pass_start),
        .valid_i(OverlapPasses ? rot_pix_q : rotating && tok_q),
        .pixel_i(pix_q),
        .pupil_i(pupil_bit[i]),
        .col_i  (rd_col_q[i*Log2N+:Log2N]),
        .gx_i   (tilt_gx),
        .gy_i   (tilt_gy),
        .a0g_i  (a0g),
        .valid_o(rot_valid[i]),
        .re_o   (rot_re[D+:DataW]),
        .im_o   (rot_im[D+:DataW]),
        .sat_o  (rot_sat[2*i+:2])
      );
    end else begin : g_no_rotator
      assign rot_valid[i]        = 1'b0;
      assign rot_re[D+:DataW]    = '0;
      assign rot_im[D+:DataW]    = '0;
      assign rot_sat[2*i+:2]     = '0;
    end
    assign fb_wdata[2*D+:2*DataW] = {y_im[D+:DataW], y_re[D+:DataW]};

    nlcwfs_lane #(
      .Log2N       (Log2N),
      .DataW       (DataW),
      .CoefW       (CoefW),
      .AmpW        (AmpW),
      .CordicIters (CordicIters),
      .CordicGuard (CordicGuard),
      .AngleW      (AngleW),
      .AngleGuard  (AngleGuard),
      .MulLatency  (MulLatency),
      .MaxSteps    (MaxSteps),
      .VariantUnits(VariantUnits),
      .Tokens      (OverlapPasses),
      .Lanes       (Lanes),
      .FwdGrow     (FwdGrow),
      .InvGrow     (InvGrow),
      .TwiddleFile (TwiddleFile),
      .CordicFile  (CordicFile),
      .TransferFile(TransferFile)
    ) u_lane (
      .clk_i        (clk_i),
      .rst_ni       (rst_ni),
      .clear_i      (OverlapPasses ? a0_start : pass_start),
      .step_i       (pass_step),
      .mode_i       (pass_mode),
      .crop_lo_i    (crop_lo),
      .crop_hi_i    (crop_hi),
      .pupamp_i     (pupamp),
      .relax_i      (relax),
      .a0g_i        (a0g),
      .inv_gain2_i  (inv_gain2),
      .x_valid_i    (lane_valid),
      .x_first_i    (lane_first),
      .x_re_i       (x_re[D+:DataW]),
      .x_im_i       (x_im[D+:DataW]),
      .tail_step_o  (tail_step_l[i]),
      .tail_plane_o (tail_plane_l[i*SW+:SW]),
      .tail_row_i   (tail_row[i*Log2N+:Log2N]),
      .tail_col_i   (tail_col[i*Log2N+:Log2N]),
      .amp_re_o     (amp_re_l[i]),
      .amp_addr_o   (amp_raddr_l[i*2*Log2N+:2*Log2N]),
      .amp_rdata_i  (amp_rdata[i*AmpW+:AmpW]),
      .pupil_re_o   (pupil_re_l[i]),
      .pupil_addr_o (pupil_addr_l[i*2*Log2N+:2*Log2N]),
      .pupil_rdata_i(pupil_bit[i]),
      .phase_re_o   (phase_re_l[i]),
      .phase_raddr_o(phase_raddr_l[i*2*Log2N+:2*Log2N]),
      .phase_rdata_i(phase_rdata[i*AngleW+:AngleW]),
      .phase_we_o   (phase_we_l[i]),
      .phase_waddr_o(phase_waddr_l[i*2*Log2N+:2*Log2N]),
      .phase_wdata_o(phase_wdata_l[i*AngleW+:AngleW]),
      .y_valid_o    (y_valid_l[i]),
      .y_re_o       (y_re[D+:DataW]),
      .y_im_o       (y_im[D+:DataW]),
      .metric_o     (metric_l[i*64+:64]),
      .sat_cnt_o    (lane_sat_l[i*LaneSatW+:LaneSatW]),
      .sat_odd_o    (lane_sat_odd_l[i*LaneSatW+:LaneSatW]),
      .tbl_we_i     (tbl_we),
      .tbl_addr_i   (tbl_addr),
      .tbl_wdata_i  (tbl_wdata)
    );
    // A lane's tail addresses are row-major pixel numbers {row, column}.
    assign {amp_rrow[i*Log2N+:Log2N], amp_rcol[i*Log2N+:Log2N]} = amp_raddr_l[i*2*Log2N+:2*Log2N];
    assign {tph_rrow[i*Log2N+:Log2N], tph_rcol[i*Log2N+:Log2N]} = phase_raddr_l[i*2*Log2N+:2*Log2N];
    assign {tph_wrow[i*Log2N+:Log2N], tph_wcol[i*Log2N+:Log2N]} = phase_waddr_l[i*2*Log2N+:2*Log2N];

    // ---- pupil mask, one copy per lane: the reader in the first pass, the tail in support passes ----
    logic [Log2N-1:0] prow, pcol;
    assign prow = pass_from_init ? rd_row[i*Log2N+:Log2N] : pupil_addr_l[i*2*Log2N+Log2N+:Log2N];
    assign pcol = pass_from_init ? rd_col[i*Log2N+:Log2N] : pupil_addr_l[i*2*Log2N+:Log2N];
    nlcwfs_pupil_mem #(
      .Log2N   (Log2N),
      .InitFile(PupilFile)
    ) u_pupil (
      .clk_i  (clk_i),
      .we_i   (pupil_we),
      .wrow_i (pupil_wrow),
      .wdata_i(pupil_wdata),
      .re_i   (pass_from_init ? rd_pixel : pupil_re_l[i]),
      .row_i  (prow),
      .col_i  (pcol),
      .bit_o  (pupil_bit[i])
    );
  end
  // Lock step: lane 0's valid bits stand for every lane's (the memory
  // enables of the tail are per pixel, so per lane).
  assign tail_step = tail_step_l[0];
  assign y_valid   = y_valid_l[0];

`ifndef SYNTHESIS
  always_ff @(posedge clk_i) begin
    assert (y_valid_l == {Lanes{y_valid}} && tail_step_l == {Lanes{tail_step}})
    else $error("nlcwfs_top: the lanes left lock step");
  end
`else
  // The other lanes' valid bits equal lane 0's (checked in simulation above).
  logic unused_lane_valid;
  assign unused_lane_valid = ^{tail_step_l, y_valid_l};
`endif

  // ---- amplitude memory: the load writes, the tail reads plane `step` ----
  nlcwfs_banked_ram #(
    .Log2N (Log2N),
    .Width (AmpW),
    .Lanes (Lanes),
    .Planes(MaxPlanes)
  ) u_amp (
    .clk_i   (clk_i),
    .re_i    (|amp_re_l),
    .rplane_i(OverlapPasses ? tail_plane_l[PW-1:0] : pass_step[PW-1:0]),
    .rrow_i  (amp_rrow),
    .rcol_i  (amp_rcol),
    .rdata_o (amp_rdata),
    .we_i    ({Lanes{amp_we}}),
    .wplane_i(amp_wplane),
    .wrow_i  (amp_wrow),
    .wcol_i  (amp_wcol),
    .wdata_i (amp_wdata)
  );

  // ---- previous-phase memory: load clears, tail reads/writes, unload reads ----
  logic                   unload_re;
  logic [Lanes*Log2N-1:0] unload_rrow, unload_rcol;
  nlcwfs_banked_ram #(
    .Log2N (Log2N),
    .Width (AngleW),
    .Lanes (Lanes),
    .Planes(1)
  ) u_phase (
    .clk_i   (clk_i),
    .re_i    (unload_active ? unload_re : |phase_re_l),
    .rplane_i(1'b0),
    .rrow_i  (unload_active ? unload_rrow : tph_rrow),
    .rcol_i  (unload_active ? unload_rcol : tph_rcol),
    .rdata_o (phase_rdata),
    .we_i    (load_active ? {Lanes{load_phase_we}} : phase_we_l),
    .wplane_i(1'b0),
    .wrow_i  (load_active ? load_phase_wrow : tph_wrow),
    .wcol_i  (load_active ? load_phase_wcol : tph_wcol),
    .wdata_i (load_active ? '0 : phase_wdata_l)
  );

  // ---- unload ----
  nlcwfs_unload #(
    .Log2N (Log2N),
    .AngleW(AngleW),
    .Lanes (Lanes)
  ) u_unload (
    .clk_i     (clk_i),
    .rst_ni    (rst_ni),
    .active_i  (unload_active),
    .re_o      (unload_re),
    .rrow_o    (unload_rrow),
    .rcol_o    (unload_rcol),
    .rdata_i   (phase_rdata),
    .m_tvalid_o(m_axis_tvalid_o),
    .m_tready_i(m_axis_tready_i),
    .m_tdata_o (m_axis_tdata_o),
    .m_tlast_o (m_axis_tlast_o),
    .done_o    (unload_done)
  );

  // ---- the metric and the saturation events, summed over the lanes ----
  // 64-bit sums that cannot wrap (the metric is < N^2 2^30), so the order
  // does not matter: the C model sums the lanes at the end of the pass.
  localparam int unsigned LanesW = LaneSatW + Log2L + 2;
  logic [LanesW-1:0] lanes_sat, lanes_odd;
  always_comb begin
    metric    = '0;
    lanes_sat = '0;
    lanes_odd = '0;
    for (int unsigned i = 0; i < Lanes; i++) begin
      metric    = metric + metric_l[i*64+:64];
      lanes_sat = lanes_sat + LanesW'(lane_sat_l[i*LaneSatW+:LaneSatW]) + LanesW'(rot_sat[2*i+:2]);
      lanes_odd = lanes_odd + LanesW'(lane_sat_odd_l[i*LaneSatW+:LaneSatW]);
    end
  end
  logic unused_lane_planes;
  assign unused_lane_planes = ^tail_plane_l;

  // The lanes' events that reach the counter: back to back, as they come;
  // overlapped, per pass parity (the rotators' are the first pass's: even),
  // each parity's sum counted when its pass's last word is written. At most
  // N^2 (6 log2 N + 10) + 2 N^2 events a pass.
  localparam int unsigned PendW = 2 * Log2N + LaneSatW + 1;
  localparam int unsigned IncW = OverlapPasses ? PendW + 1 : LanesW;
  logic [IncW-1:0] lanes_inc;
  if (OverlapPasses) begin : g_sat_slots
    logic [PendW-1:0] even_q, odd_q, even_now, odd_now;
    logic             ws, commit;
    assign odd_now   = PendW'(lanes_odd);
    assign even_now  = PendW'(lanes_sat) - PendW'(lanes_odd);
    assign ws        = passes[0];  // the parity of the pass the writer is on
    assign commit    = pass_last && pass_run;
    assign lanes_inc = !commit ? '0 : ws ? IncW'(odd_q) + IncW'(odd_now) : IncW'(even_q) + IncW'(even_now);
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        even_q <= '0;
        odd_q  <= '0;
      end else if (a0_start) begin
        even_q <= '0;  // a dropped pass's events go with it
        odd_q  <= '0;
      end else begin
        even_q <= commit && !ws ? '0 : even_q + even_now;
        odd_q  <= commit && ws ? '0 : odd_q + odd_now;
      end
    end
  end else begin : g_sat_direct
    assign lanes_inc = lanes_sat;
    logic unused_odd;
    assign unused_odd = ^lanes_odd;
  end

  nlcwfs_sat_counter #(
    .IncW(IncW)
  ) u_sat (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .clear_i (frame_start),
    .inc_i   (lanes_inc + IncW'(load_sat) + (a0_done ? IncW'(a0_sat) : '0) + IncW'({a0g_done & a0g_sat})),
    .count_o (sat_count),
    .sticky_o(sat_sticky)
  );
endmodule
