// The load of a frame (hls/reconstruct.hpp detail::load_planes): P planes of
// N^2 16-bit detector words from an AXI4-Stream slave (row-major, in the
// plane order of the transfer tables, TLAST on every plane's last beat),
// Lanes words per beat (word k in tdata bits [16k +: 16], consecutive columns
// of one row), one beat per clock when TVALID allows, each word into its own
// amplitude square root (rtl/nlcwfs_sqrt_amp.sv, SqrtLatency clocks) and on
// into the amplitude memory at (plane, row, column): Lanes consecutive
// columns, Lanes distinct banks (rtl/nlcwfs_banked_ram.sv). While plane 1
// streams in, the words inside the detector window are summed (the start
// amplitude's numerator) and the previous-phase memory is cleared. With
// Tilt (the GS variant units), every plane's window words also give its
// moment sums S_p = sum w, X_p = sum w (c - N/2), Y_p = sum w (r - N/2)
// (hls/tilt.hpp TiltSums), for the tilt start's slopes
// (rtl/nlcwfs_tilt_slope.sv); they hold after the load, read a plane at a
// time (tilt_plane_i, combinational).
//
// Framing (docs/architecture.md, "Status and errors"): a TLAST before a
// plane's last beat is a short plane, the plane's last beat without TLAST a
// long plane; either raises error_o in the cycle of that beat and stops the
// load (the frame control drains a long frame up to its TLAST). done_o comes
// in the cycle of the last amplitude write: without stalls, P N^2 / Lanes +
// SqrtLatency cycles after the first (hls/cycles.hpp load).
module nlcwfs_load #(
  parameter int unsigned Log2N      = 7,
  parameter int unsigned MaxPlanes  = 8,
  parameter int unsigned AmpW       = 17,
  parameter int unsigned SqrtGuard  = 2,
  parameter int unsigned GainW      = 18,
  parameter int unsigned MulLatency = 3,
  parameter int unsigned Lanes      = 1,
  parameter bit          Tilt       = 1'b0,
  parameter int unsigned SumW       = 2 * Log2N + 16,  // S_p < N^2 2^16
  parameter int unsigned MomW       = 3 * Log2N + 16   // |X_p|, |Y_p| <= (N/2) S_p, signed
) (
  input  logic                                clk_i,
  input  logic                                rst_ni,
  input  logic                                clear_i,   // first cycle of a frame: clears the sum
  input  logic                                active_i,  // the frame control is in its load state
  input  logic [$clog2(MaxPlanes+1)-1:0]      planes_i,
  input  logic [Log2N:0]                      crop_lo_i,
  input  logic [Log2N:0]                      crop_hi_i,
  input  logic [GainW-1:0]                    gain_i,
  // AXI4-Stream slave
  input  logic                                s_tvalid_i,
  output logic                                s_tready_o,
  input  logic [16*Lanes-1:0]                 s_tdata_i,
  input  logic                                s_tlast_i,
  // amplitude memory write port: one plane, lane k at (row, column k)
  output logic                                amp_we_o,
  output logic [$clog2(MaxPlanes)-1:0]        amp_wplane_o,
  output logic [Lanes*Log2N-1:0]              amp_wrow_o,
  output logic [Lanes*Log2N-1:0]              amp_wcol_o,
  output logic [Lanes*AmpW-1:0]               amp_wdata_o,
  // previous-phase memory clear
  output logic                                phase_we_o,
  output logic [Lanes*Log2N-1:0]              phase_wrow_o,
  output logic [Lanes*Log2N-1:0]              phase_wcol_o,
  // plane-1 window sum, amplitude saturation events, end and errors
  output logic [35:0]                         sum_o,
  input  logic [$clog2(MaxPlanes)-1:0]        tilt_plane_i,  // the plane whose moment sums are read
  output logic [SumW-1:0]                     tilt_s_o,
  output logic [MomW-1:0]                     tilt_x_o,
  output logic [MomW-1:0]                     tilt_y_o,
  output logic [$clog2(Lanes+1)-1:0]          sat_o,
  output logic                                done_o,
  output logic                                short_o,
  output logic                                long_o
);
  localparam int unsigned PW = $clog2(MaxPlanes);
  localparam int unsigned Log2L = $clog2(Lanes);
  localparam int unsigned GW = 2 * Log2N - Log2L;  // beat index within a plane
  localparam int unsigned AW = PW + GW;
  localparam int unsigned SatW = $clog2(Lanes + 1);
  localparam int unsigned SqrtLatency = AmpW + SqrtGuard + MulLatency + 1;  // hls/params.hpp kSqrtLatency

  // Beats accepted: plane and beat of the next one; amplitude beats written.
  logic [PW:0]   plane_q;
  logic [GW-1:0] beat_q;
  logic [AW:0]   written_q;
  logic          stopped_q;  // a framing error stopped this load
  logic [AW:0]   total;

  assign total      = (AW + 1)'(planes_i) << GW;
  assign s_tready_o = active_i && !stopped_q && (PW + 1)'(plane_q) < (PW + 1)'(planes_i);

  logic accept, last_of_plane;
  assign accept        = s_tvalid_i && s_tready_o;
  assign last_of_plane = beat_q == {GW{1'b1}};
  assign short_o       = accept && s_tlast_i && !last_of_plane;
  assign long_o        = accept && !s_tlast_i && last_of_plane;

  // The row of the beat and word k's column (rtl/nlcwfs_beat_pixels.sv);
  // the previous-phase memory is cleared at those pixels.
  logic [Log2N-1:0]       y;
  logic [Lanes*Log2N-1:0] cols;
  nlcwfs_beat_pixels #(
    .Log2N(Log2N),
    .Lanes(Lanes)
  ) u_pixels (
    .beat_i(beat_q),
    .row_o (y),
    .rows_o(phase_wrow_o),
    .cols_o(cols)
  );
  assign phase_wcol_o = cols;

  // Plane 1 inside the detector window [crop_lo, crop_hi)^2, word by word.
  logic [35:0]      beat_sum;
  logic [Log2N-1:0] x;
  always_comb begin
    beat_sum = '0;
    x        = cols[0+:Log2N];
    for (int unsigned k = 0; k < Lanes; k++) begin
      x = cols[k*Log2N+:Log2N];
      if ({1'b0, y} >= crop_lo_i && {1'b0, y} < crop_hi_i && {1'b0, x} >= crop_lo_i && {1'b0, x} < crop_hi_i)
        beat_sum = beat_sum + 36'(s_tdata_i[16*k+:16]);
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      plane_q   <= '0;
      beat_q    <= '0;
      written_q <= '0;
      stopped_q <= 1'b0;
    end else if (!active_i) begin
      plane_q   <= '0;
      beat_q    <= '0;
      written_q <= '0;
      stopped_q <= 1'b0;
    end else begin
      if (accept) begin
        beat_q <= beat_q + 1'b1;
        if (last_of_plane) plane_q <= plane_q + 1'b1;
        if (short_o || long_o) stopped_q <= 1'b1;
      end
      if (amp_we_o) written_q <= written_q + 1'b1;
    end
  end

  // The sum stays after the load: the start amplitude reads it (rtl/nlcwfs_a0.sv).
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) sum_o <= '0;
    else if (clear_i) sum_o <= '0;
    else if (accept && plane_q == '0) sum_o <= sum_o + beat_sum;
  end

  assign phase_we_o = accept && plane_q == '0;

  // The moment sums of every plane, without a multiplier. Per beat (one row,
  // Lanes consecutive columns from c0 = b Lanes, b the beat of the row) its
  // window sum B and K_b = sum_k k w_k (constant shifts); per row the running
  // sum R; per plane S += B, V += R (after this beat), K += K_b and, at a
  // row's last beat, U += S (after it). With M = N / Lanes beats a row,
  //     sum_rows sum_b b B_b = M S - V,   sum_r r rowsum_r = N S - U,
  // so X = (N/2) S - Lanes V + K and Y = (N/2) S - U, the sums of hls/tilt.hpp
  // TiltSums exactly (integers; docs/architecture.md, "The tilt start").
  // One set of adders runs the plane that streams in; at its last beat the
  // four sums go into that plane's row of a small memory, which the slope
  // unit reads (tilt_plane_i) after the load.
  if (Tilt) begin : g_tilt
    localparam int unsigned BW = Log2N - Log2L;  // beat within a row
    logic [35:0]      win_sum;
    logic [MomW-1:0]  win_k;
    always_comb begin
      win_sum = '0;
      win_k   = '0;
      for (int unsigned k = 0; k < Lanes; k++) begin
        if ({1'b0, y} >= crop_lo_i && {1'b0, y} < crop_hi_i && {1'b0, cols[k*Log2N+:Log2N]} >= crop_lo_i &&
            {1'b0, cols[k*Log2N+:Log2N]} < crop_hi_i) begin
          win_sum = win_sum + 36'(s_tdata_i[16*k+:16]);
          for (int unsigned b = 0; b < 5; b++)
            if (((k >> b) & 1) != 0) win_k = win_k + (MomW'(s_tdata_i[16*k+:16]) << b);
        end
      end
    end
    logic row_first, row_last, plane_first, take;
    if (BW > 0) begin : g_beats
      assign row_first = beat_q[BW-1:0] == '0;
      assign row_last  = beat_q[BW-1:0] == '1;
    end else begin : g_one_beat
      assign row_first = 1'b1;
      assign row_last  = 1'b1;
    end
    assign plane_first = beat_q == '0;
    assign take        = accept && !short_o && !long_o;
    // This plane's sums (R, S, U, V, K), the beat added.
    logic [MomW-1:0] r_q, u_q, v_q, k_q, r_d, u_d, v_d, k_d;
    logic [SumW-1:0] s_q, s_d;
    assign r_d = (row_first ? '0 : r_q) + MomW'(win_sum);
    assign s_d = (plane_first ? '0 : s_q) + SumW'(win_sum);
    assign v_d = (plane_first ? '0 : v_q) + r_d;
    assign k_d = (plane_first ? '0 : k_q) + win_k;
    assign u_d = (plane_first ? '0 : u_q) + (row_last ? MomW'(s_d) : '0);
    always_ff @(posedge clk_i) begin
      if (take) begin
        r_q <= r_d;
        s_q <= s_d;
        u_q <= u_d;
        v_q <= v_d;
        k_q <= k_d;
      end
    end
    // The planes' sums; a plane never loaded reads as whatever it held,
    // and the slope unit reads planes 0 .. P - 1 only.
    logic [SumW+3*MomW-1:0] sums [MaxPlanes];
    always_ff @(posedge clk_i) begin
      if (take && last_of_plane) sums[plane_q[PW-1:0]] <= {k_d, v_d, u_d, s_d};
    end
    logic [SumW-1:0] rs;
    logic [MomW-1:0] ru, rv, rk, s_half;
    assign {rk, rv, ru, rs} = sums[tilt_plane_i];
    assign s_half   = MomW'(rs) << (Log2N - 1);
    assign tilt_s_o = rs;
    assign tilt_x_o = s_half - (rv << Log2L) + rk;
    assign tilt_y_o = s_half - ru;
  end else begin : g_no_tilt
    assign tilt_s_o = '0;
    assign tilt_x_o = '0;
    assign tilt_y_o = '0;
    logic unused_tilt_plane;
    assign unused_tilt_plane = ^tilt_plane_i;
  end

  // The square roots, one per word, and the beat's address alongside them.
  logic [Lanes-1:0] root_valid, root_sat;
  logic [AW-1:0]    root_addr;
  for (genvar k = 0; k < Lanes; k++) begin : g_word
    nlcwfs_sqrt_amp #(
      .AmpW      (AmpW),
      .SqrtGuard (SqrtGuard),
      .GainW     (GainW),
      .MulLatency(MulLatency)
    ) u_sqrt (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(accept && !short_o && !long_o),
      .word_i (s_tdata_i[16*k+:16]),
      .gain_i (gain_i),
      .valid_o(root_valid[k]),
      .amp_o  (amp_wdata_o[k*AmpW+:AmpW]),
      .sat_o  (root_sat[k])
    );
  end
  nlcwfs_cordic_delay #(
    .Width(AW),
    .Depth(SqrtLatency)
  ) u_addr (
    .clk_i(clk_i),
    .d_i  ({plane_q[PW-1:0], beat_q}),
    .q_o  (root_addr)
  );

  // Lane k's (row, column) of the beat whose roots come out now.
  logic [Log2N-1:0] root_row_unused;
  nlcwfs_beat_pixels #(
    .Log2N(Log2N),
    .Lanes(Lanes)
  ) u_root_pixels (
    .beat_i(root_addr[GW-1:0]),
    .row_o (root_row_unused),
    .rows_o(amp_wrow_o),
    .cols_o(amp_wcol_o)
  );
  assign amp_wplane_o = root_addr[AW-1-:PW];

  always_comb begin
    sat_o = '0;
    for (int unsigned k = 0; k < Lanes; k++) sat_o = sat_o + SatW'(root_sat[k]);
  end

  // The roots run in lock step: root 0's valid stands for all of them.
  logic unused_valid;
  assign unused_valid = ^root_valid;
  assign amp_we_o = root_valid[0] && active_i && !stopped_q;
  assign done_o   = amp_we_o && written_q + 1'b1 == total;
endmodule
