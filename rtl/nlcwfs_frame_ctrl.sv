// The frame control of the loop (hls/reconstruct.hpp reconstruct<P>): one
// state per phase of a frame, the pass schedule of the GS loop, the status
// word and the cycle counters.
//
//   IDLE    waits for start_i. The configuration is checked (KernelConfig::
//           check: planes 1..MaxPlanes, max_iter 1..255, 0 <= crop_lo <
//           crop_hi <= N, n_pupil 1..N^2, inv_npupil > 0, relax 1..2^17-1,
//           relax_escape 0..2^17-1, escape_shift 0..63, every tilt weight
//           |w| < 2^38, no variant without VariantUnits); a bad one ends the
//           frame with only the bad_config bit, reading no word. A good one
//           is latched (the registers may change during the frame), but
//           for the tilt weights: like the tables, they are read where
//           they are and must not change during a frame.
//   LOAD    the load unit runs (rtl/nlcwfs_load.sv); in the cycle of the last
//           amplitude write the start amplitude begins (a0_start_o).
//   A0      until the start amplitude is done (rtl/nlcwfs_a0.sv, 59 cycles),
//           and with the tilt start the slopes after it (a0_done_i is then
//           the slope unit's done: rtl/nlcwfs_top.sv).
//   PASS    2 (P + 1) passes per loop, back to back (the next pass's first
//           cycle follows the last write of the one before): pass j reads in
//           column order when j is odd, uses transfer step j / 2, replaces the
//           amplitude of plane j / 2 on the column pass of steps < P, and
//           applies the pupil support on the column pass of step P, whose
//           metric ends the loop: converged when metric < tol_sq_n, or out of
//           loops at max_iter. The frame's first row pass reads a0. With
//           relax_escape != 0, loop k >= 3 (1-based) runs at relax_escape
//           when the metric of loop k - 1 exceeds that of loop k - 2
//           shifted right by escape_shift (the escape relaxation,
//           KernelConfig::relax_escape); relax_o is chosen at each loop's end.
//   UNLOAD  the phase words out (rtl/nlcwfs_unload.sv).
//   DRAIN   after a long plane: words are taken and dropped up to TLAST.
//   DONE    one cycle: done_o, the status word final.
// Overlap (the overlapped passes, hls::Params::kOverlapPasses;
// docs/architecture.md, "Overlapped passes"): the reader streams tokens
// through PASS (pass_run_o) and starts the next pass Gap junk tokens after
// the last pixel of the one before (Gap + TiltLatency after the tilt
// start's rotator pass: gap_len_o, gap_done_i) instead of after its last
// write. The reader's pass (the settings pass_*_o) then runs ahead of the
// writer's (the loop's end, the metric, the counters): after a loop's last
// pass the reader has begun the next loop's first, unless the loop is the
// frame's last allowed one; a frame that stops early leaves it unwritten
// (the writes end with PASS), and its saturation events uncounted
// (rtl/nlcwfs_top.sv). Every count below is the writer's, so a pass counts
// from the last write before it to its own.
// The status word is hls/params.hpp Status, bit for bit; a frame with a
// framing or configuration error holds only its error bit. start_i outside
// IDLE is ignored and sets start_while_busy in that frame's status.
// Cycle counters (no stalls: hls/cycles.hpp, asserted by testbench/): the
// load (LOAD + A0), every pass (min, max, last), the last loop, the unload,
// the frame (first LOAD cycle to the last UNLOAD cycle).
module nlcwfs_frame_ctrl #(
  parameter int unsigned Log2N     = 7,
  parameter int unsigned MaxPlanes = 8,
  parameter bit          VariantUnits = 1'b0,  // the GS variant units (nlcwfs_tail, nlcwfs_a0_gain)
  parameter bit          Overlap      = 1'b0,  // overlapped passes (above)
  parameter int unsigned Gap          = 16,    // Overlap: hls::CycleModel::gap()
  parameter int unsigned TiltLatency  = 20     // Overlap: hls::Params::kTiltLatency, the rotator's
) (
  input  logic                           clk_i,
  input  logic                           rst_ni,
  input  logic                           start_i,
  // configuration registers
  input  logic [31:0]                    planes_i,
  input  logic [31:0]                    max_iter_i,
  input  logic [31:0]                    crop_lo_i,
  input  logic [31:0]                    crop_hi_i,
  input  logic [31:0]                    n_pupil_i,
  input  logic [63:0]                    tol_sq_n_i,
  input  logic [63:0]                    inv_npupil_i,
  input  logic [31:0]                    variants_i,     // bit 0: pupil-amplitude reset
  input  logic [31:0]                    relax_i,        // Q1.16
  input  logic [31:0]                    relax_escape_i, // Q1.16, 0: off
  input  logic [31:0]                    escape_shift_i,
  input  logic [8*64-1:0]                tilt_w_i,       // TILT_W 0..7, checked here (a table: not latched)
  output logic                           tilt_o,         // the tilt start (VARIANTS bit 1)
  // the latched configuration, for the units
  output logic [$clog2(MaxPlanes+1)-1:0] planes_o,
  output logic [Log2N:0]                 crop_lo_o,
  output logic [Log2N:0]                 crop_hi_o,
  output logic [40:0]                    inv_npupil_o,
  output logic                           pupamp_o,
  output logic [16:0]                    relax_o,
  // units
  output logic                           frame_start_o,  // the accepted start: clear the counters, the sum
  output logic                           load_active_o,
  input  logic                           load_done_i,
  input  logic                           load_short_i,
  input  logic                           load_long_i,
  output logic                           drain_active_o,
  input  logic                           drain_last_i,   // a TLAST word taken while draining
  output logic                           a0_start_o,
  input  logic                           a0_done_i,
  output logic                           pass_start_o,
  output logic                           pass_columns_o,
  output logic [$clog2(MaxPlanes+1)-1:0] pass_step_o,
  output logic [1:0]                     pass_mode_o,    // 0 plain, 1 replace, 2 support
  output logic                           pass_from_init_o,
  input  logic                           pass_last_i,    // the pass's last write is this cycle
  output logic                           pass_run_o,     // Overlap: the reader streams tokens
  output logic [15:0]                    gap_len_o,      // Overlap: junk tokens after the reader's pass
  input  logic                           gap_done_i,     // Overlap: the gap's last junk token is this cycle
  input  logic [63:0]                    metric_i,
  output logic                           metric_valid_o,
  output logic                           unload_active_o,
  input  logic                           unload_done_i,
  // saturation counter
  input  logic [31:0]                    sat_count_i,
  input  logic                           sat_sticky_i,
  // results
  output logic                           busy_o,
  output logic                           done_o,
  output logic [63:0]                    status_o,
  output logic [31:0]                    cyc_load_o,
  output logic [31:0]                    cyc_pass_last_o,
  output logic [31:0]                    cyc_pass_min_o,
  output logic [31:0]                    cyc_pass_max_o,
  output logic [31:0]                    cyc_iter_last_o,
  output logic [31:0]                    cyc_unload_o,
  output logic [63:0]                    cyc_frame_o,
  output logic [31:0]                    passes_o
);
  localparam int unsigned N = 1 << Log2N;
  localparam int unsigned SW = $clog2(MaxPlanes + 1);

  typedef enum logic [2:0] {
    StIdle,
    StLoad,
    StA0,
    StPass,
    StUnload,
    StDrain,
    StDone
  } state_e;

  state_e state_q, state_d;

  // ---- configuration check (KernelConfig::check) ----
  logic config_ok;
  assign config_ok = planes_i >= 32'd1 && planes_i <= 32'(MaxPlanes) && max_iter_i >= 32'd1 &&
                     max_iter_i <= 32'd255 && crop_lo_i < crop_hi_i && crop_hi_i <= 32'(N) &&
                     n_pupil_i >= 32'd1 && n_pupil_i <= 32'(N * N) && inv_npupil_i != '0 &&
                     inv_npupil_i[63:41] == '0 && relax_i != '0 && relax_i <= 32'h1_ffff &&
                     relax_escape_i <= 32'h1_ffff && escape_shift_i <= 32'd63 && weights_ok &&
                     (VariantUnits || (variants_i[1:0] == '0 && relax_i == 32'h1_0000 && relax_escape_i == '0));
  logic unused_variant_bits;
  assign unused_variant_bits = ^variants_i[31:2];
  // |w| < 2^38 for all eight weights: bits 63..38 a sign extension, and not -2^38.
  logic weights_ok;
  always_comb begin
    weights_ok = 1'b1;
    for (int unsigned p = 0; p < 8; p++)
      if (!(tilt_w_i[64*p+38+:26] == '0 || (tilt_w_i[64*p+38+:26] == '1 && tilt_w_i[64*p+:38] != '0)))
        weights_ok = 1'b0;
  end

  // ---- latched configuration ----
  logic [7:0]  max_iter_q;
  logic [63:0] tol_q;
  logic [16:0] relax_q, relax_escape_q;  // the latched words; relax_o is the one of the loop
  logic [5:0]  escape_shift_q;
  logic [63:0] metric_last_q;            // the metric of the loop before (the escape test)
  logic [7:0]  iter_q;                   // loops done (the pass schedule, below)
  logic        loop_ends, escape_next;
  assign escape_next = relax_escape_q != '0 && iter_q != '0 && metric_i > (metric_last_q >> escape_shift_q);
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      planes_o     <= '0;
      max_iter_q   <= '0;
      crop_lo_o    <= '0;
      crop_hi_o    <= '0;
      tol_q        <= '0;
      inv_npupil_o <= '0;
      pupamp_o     <= 1'b0;
      tilt_o       <= 1'b0;
      relax_o      <= 17'h1_0000;
      relax_q      <= 17'h1_0000;
      relax_escape_q <= '0;
      escape_shift_q <= '0;
      metric_last_q  <= '0;
    end else if (state_q == StIdle && start_i && config_ok) begin
      planes_o     <= planes_i[SW-1:0];
      max_iter_q   <= max_iter_i[7:0];
      crop_lo_o    <= crop_lo_i[Log2N:0];
      crop_hi_o    <= crop_hi_i[Log2N:0];
      tol_q        <= tol_sq_n_i;
      inv_npupil_o <= inv_npupil_i[40:0];
      pupamp_o     <= variants_i[0];
      tilt_o       <= variants_i[1];
      relax_o      <= relax_i[16:0];
      relax_q      <= relax_i[16:0];
      relax_escape_q <= relax_escape_i[16:0];
      escape_shift_q <= escape_shift_i[5:0];
    end else if (state_q == StPass && loop_ends) begin
      metric_last_q <= metric_i;
      relax_o       <= escape_next ? relax_escape_q : relax_q;
    end
  end

  // ---- the pass schedule ----
  logic [SW:0]   pass_q;          // the writer's pass within the loop, 0 .. 2P + 1
  logic          pass_start_q;
  logic          converged_q, short_q, long_q, bad_q, busy_start_q;
  logic          last_pass_of_loop, converged_now;
  logic [SW:0]   rd_pass;         // the reader's pass within the loop, and its loop
  logic [7:0]    rd_iter;
  logic          start_next;      // Overlap: the reader begins its next pass next cycle

  assign pass_columns_o    = rd_pass[0];
  assign pass_step_o       = SW'(rd_pass >> 1);
  assign pass_mode_o       = !rd_pass[0] ? 2'd0 : (pass_step_o == planes_o ? 2'd2 : 2'd1);
  assign pass_from_init_o  = rd_iter == '0 && rd_pass == '0;
  assign pass_start_o      = pass_start_q;
  assign last_pass_of_loop = pass_q == {SW'(pass_q >> 1), 1'b1} && SW'(pass_q >> 1) == planes_o;

  if (!Overlap) begin : g_back_to_back
    // the reader is on the writer's pass
    assign rd_pass    = pass_q;
    assign rd_iter    = iter_q;
    assign start_next = 1'b0;
    assign pass_run_o = 1'b0;
    assign gap_len_o  = '0;
    logic unused_gap;
    assign unused_gap = gap_done_i;
  end else begin : g_overlap
    logic [SW:0] rd_pass_q;
    logic [7:0]  rd_iter_q;
    logic        rd_loop_last, has_next;
    assign rd_pass      = rd_pass_q;
    assign rd_iter      = rd_iter_q;
    assign rd_loop_last = rd_pass_q == {SW'(rd_pass_q >> 1), 1'b1} && SW'(rd_pass_q >> 1) == planes_o;
    assign has_next     = !(rd_loop_last && rd_iter_q + 1'b1 == max_iter_q);
    assign start_next   = state_q == StPass && state_d == StPass && gap_done_i && has_next;
    assign pass_run_o   = state_q == StPass;
    assign gap_len_o    = 16'(Gap) + (tilt_o && pass_from_init_o ? 16'(TiltLatency) : 16'd0);
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        rd_pass_q <= '0;
        rd_iter_q <= '0;
      end else if (state_q == StIdle && start_i) begin
        rd_pass_q <= '0;
        rd_iter_q <= '0;
      end else if (start_next) begin
        rd_pass_q <= rd_loop_last ? '0 : rd_pass_q + 1'b1;
        if (rd_loop_last) rd_iter_q <= rd_iter_q + 1'b1;
      end
    end
  end
  assign converged_now     = metric_i < tol_q;
  assign loop_ends         = pass_last_i && last_pass_of_loop;
  assign metric_valid_o    = loop_ends;

  assign frame_start_o   = state_q == StIdle && start_i && config_ok;
  assign load_active_o   = state_q == StLoad;
  assign drain_active_o  = state_q == StDrain;
  assign unload_active_o = state_q == StUnload;
  assign a0_start_o      = state_q == StLoad && load_done_i;
  assign busy_o          = state_q != StIdle;
  assign done_o          = state_q == StDone;

  always_comb begin
    state_d = state_q;
    unique case (state_q)
      StIdle:   if (start_i) state_d = config_ok ? StLoad : StDone;
      StLoad: begin
        if (load_short_i) state_d = StDone;
        else if (load_long_i) state_d = StDrain;
        else if (load_done_i) state_d = StA0;
      end
      StA0:     if (a0_done_i) state_d = StPass;
      StPass: begin
        if (loop_ends && (converged_now || iter_q + 1'b1 == max_iter_q)) state_d = StUnload;
      end
      StUnload: if (unload_done_i) state_d = StDone;
      StDrain:  if (drain_last_i) state_d = StDone;
      StDone:   state_d = StIdle;
      default:  state_d = StIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q      <= StIdle;
      iter_q       <= '0;
      pass_q       <= '0;
      pass_start_q <= 1'b0;
      converged_q  <= 1'b0;
      short_q      <= 1'b0;
      long_q       <= 1'b0;
      bad_q        <= 1'b0;
      busy_start_q <= 1'b0;
    end else begin
      state_q      <= state_d;
      pass_start_q <= (state_q == StA0 && a0_done_i) ||
                      (Overlap ? start_next : state_q == StPass && pass_last_i && state_d == StPass);
      if (state_q == StIdle && start_i) begin
        iter_q       <= '0;
        pass_q       <= '0;
        converged_q  <= 1'b0;
        short_q      <= 1'b0;
        long_q       <= 1'b0;
        bad_q        <= !config_ok;
        busy_start_q <= 1'b0;
      end else begin
        if (start_i && state_q != StIdle) busy_start_q <= 1'b1;
        if (state_q == StLoad && load_short_i) short_q <= 1'b1;
        if (state_q == StLoad && load_long_i) long_q <= 1'b1;
        if (state_q == StPass && pass_last_i) begin
          if (last_pass_of_loop) begin
            pass_q      <= '0;
            iter_q      <= iter_q + 1'b1;
            converged_q <= converged_now;
          end else begin
            pass_q <= pass_q + 1'b1;
          end
        end
      end
    end
  end

  // ---- status word (hls/params.hpp Status::pack) ----
  logic error;
  assign error = short_q || long_q || bad_q;
  assign status_o = error ? {50'b0, busy_start_q, bad_q, long_q, short_q, 10'b0} :
                            {sat_count_i, 18'b0, busy_start_q, 3'b0, sat_sticky_i, converged_q, iter_q};

  // ---- cycle counters ----
  logic [31:0] pass_cnt_q, iter_cnt_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cyc_load_o      <= '0;
      cyc_pass_last_o <= '0;
      cyc_pass_min_o  <= '0;
      cyc_pass_max_o  <= '0;
      cyc_iter_last_o <= '0;
      cyc_unload_o    <= '0;
      cyc_frame_o     <= '0;
      passes_o        <= '0;
      pass_cnt_q      <= '0;
      iter_cnt_q      <= '0;
    end else if (frame_start_o) begin
      cyc_load_o      <= '0;
      cyc_pass_last_o <= '0;
      cyc_pass_min_o  <= '1;
      cyc_pass_max_o  <= '0;
      cyc_iter_last_o <= '0;
      cyc_unload_o    <= '0;
      cyc_frame_o     <= '0;
      passes_o        <= '0;
      pass_cnt_q      <= '0;
      iter_cnt_q      <= '0;
    end else begin
      // (== chains, not `inside`: yosys 0.23 does not parse set membership.)
      if (state_q == StLoad || state_q == StA0 || state_q == StPass || state_q == StUnload)
        cyc_frame_o <= cyc_frame_o + 1'b1;
      if (state_q == StLoad || state_q == StA0) cyc_load_o <= cyc_load_o + 1'b1;
      if (state_q == StUnload) cyc_unload_o <= cyc_unload_o + 1'b1;
      if (state_q == StPass) begin
        if (pass_last_i) begin
          cyc_pass_last_o <= pass_cnt_q + 1'b1;
          if (pass_cnt_q + 1'b1 < cyc_pass_min_o) cyc_pass_min_o <= pass_cnt_q + 1'b1;
          if (pass_cnt_q + 1'b1 > cyc_pass_max_o) cyc_pass_max_o <= pass_cnt_q + 1'b1;
          passes_o   <= passes_o + 1'b1;
          pass_cnt_q <= '0;
          if (last_pass_of_loop) begin
            cyc_iter_last_o <= iter_cnt_q + 1'b1;
            iter_cnt_q      <= '0;
          end else begin
            iter_cnt_q <= iter_cnt_q + 1'b1;
          end
        end else begin
          pass_cnt_q <= pass_cnt_q + 1'b1;
          iter_cnt_q <= iter_cnt_q + 1'b1;
        end
      end
    end
  end
endmodule
