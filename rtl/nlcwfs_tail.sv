// The tail unit behind the IFFT: exactly the C model's hls::tail_unit<P>
// (hls/tail.hpp, called by PassEngine<P> in hls/pass.hpp for every sample),
// one sample per clock, fully pipelined (docs/architecture.md,
// "The tail unit" and "Convergence on chip"; docs/numerics.md, "CORDIC").
//
//   u = the input's raw bits read as Data = fixed<DataW, 1>
//   plain    y = u
//   replace  outside the detector window (row or col outside [crop_lo,
//            crop_hi)) y = u; inside, y = cordic_rotate(amp[a], dirs) with
//            dirs = cordic_vector(u).dirs: the stored amplitude (1/K_n
//            folded in) along the phase of u, converted into Data with
//            AP_RND_CONV / AP_SAT (two conversions, sat_cnt_o events)
//   support  outside the pupil y = 0; inside y = u, and ang =
//            cordic_angle(dirs) (turns, AngleW bits), d = ang - phase[a]
//            (wraps), metric += d * d, phase[a] = ang
// (mode_i 3 behaves as plain; the C model has no such mode.)
//
// Pipeline, for a sample visible at the input in cycle t (stage k is visible
// in cycle t + k), N = CordicIters:
//   k = 1, 2          nlcwfs_cordic_norm: common normalising shift, then
//                     guard bits, zero replacement and the half-turn flip
//   k = 3 .. N+2      vectoring steps i = 0 .. N-1 (nlcwfs_cordic_vec_stage),
//                     the angle accumulated alongside
//   cycle t+N+1       amp / pupil / phase reads issued (the address delayed)
//   cycle t+N+2       their data arrive; the angle is rounded to AngleW bits
//                     and the previous angle subtracted; rotation step 0
//                     starts from (amp << G, 0)
//   k = N+3 .. 2N+2   rotation steps i = 0 .. N-1 (nlcwfs_cordic_rot_stage)
//   k = N+3           phase write (new angle), the difference squared
//   k = N+4           squares summed into the metric (visible at t+N+5)
//   k = 2N+3          the rotation result negated back if flipped
//   k = 2N+4          the two AP_RND_CONV / AP_SAT conversions into Data
//                     (nlcwfs_round_sat_c) and the mode select: y_o, valid_o,
//                     sat_cnt_o
// Latency = 2 N + 4 = hls::Params::kTailLatency + 1 (the C model's tail
// output register) in every mode. The metric holds the pass's sum from N + 5
// cycles after its last sample, before that sample leaves; clear_i zeroes it.
//
// Widths (fixedpoint/cordic.hpp derives them):
//   Wv   = DataW + CordicGuard + 2 (24): vectoring x, y
//   Wr   = AmpW + 1 + CordicGuard + 2 (24): rotation x, y (the model's
//          storage bits of Amp + G + 2)
//   B    = AngleW + AngleGuard (20): the angle accumulator, mod one turn
//   the rotation result has AmpW + CordicGuard fraction bits; Data has
//   DataW - 1: the conversion drops AmpW + CordicGuard + 1 - DataW bits (4).
//   d * d: AngleW x AngleW signed (one DSP48E2), at most 2^(2 AngleW - 2)
// Memory ports: address (and enable) out in cycle c, data in during c+1.
// The amplitude plane is the caller's part of the address. sat_cnt_o comes
// with valid_o (the events of that output sample, 0 in other cycles).
// mode_i, crop_lo_i, crop_hi_i are sampled with each sample at the input.
// Datapath and delay-line registers have no reset; the valid pipeline, the
// phase write enable, sat_cnt_o and the metric do.
module nlcwfs_tail #(
  parameter int unsigned Log2N       = 7,
  parameter int unsigned DataW       = 18,
  parameter int unsigned AmpW        = 17,
  parameter int unsigned CordicIters = 16,
  parameter int unsigned CordicGuard = 4,
  parameter int unsigned AngleW      = 16,
  parameter int unsigned AngleGuard  = 4,
  parameter int unsigned Latency     = 2 * CordicIters + 4,
  parameter              CordicFile  = ""  // <cfg>_cordic.mem (untyped: yosys 0.23 has no `parameter string`)
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 clear_i,
  input  logic [1:0]           mode_i,
  input  logic [Log2N:0]       crop_lo_i,
  input  logic [Log2N:0]       crop_hi_i,
  input  logic                 valid_i,
  input  logic [DataW-1:0]     x_re_i,
  input  logic [DataW-1:0]     x_im_i,
  input  logic [Log2N-1:0]     row_i,
  input  logic [Log2N-1:0]     col_i,
  output logic                 amp_re_o,
  output logic [2*Log2N-1:0]   amp_addr_o,
  input  logic [AmpW-1:0]      amp_rdata_i,
  output logic                 pupil_re_o,
  output logic [2*Log2N-1:0]   pupil_addr_o,
  input  logic                 pupil_rdata_i,
  output logic                 phase_re_o,
  output logic [2*Log2N-1:0]   phase_raddr_o,
  input  logic [AngleW-1:0]    phase_rdata_i,
  output logic                 phase_we_o,
  output logic [2*Log2N-1:0]   phase_waddr_o,
  output logic [AngleW-1:0]    phase_wdata_o,
  output logic                 valid_o,
  output logic [DataW-1:0]     y_re_o,
  output logic [DataW-1:0]     y_im_o,
  output logic [63:0]          metric_o,
  output logic [1:0]           sat_cnt_o
);
  localparam int unsigned N       = CordicIters;
  localparam int unsigned G       = CordicGuard;
  localparam int unsigned Wv      = DataW + G + 2;
  localparam int unsigned Wr      = AmpW + 1 + G + 2;
  localparam int unsigned B       = AngleW + AngleGuard;
  localparam int unsigned AddrW   = 2 * Log2N;
  localparam int unsigned RotDrop = AmpW + G + 1 - DataW;

  if (Latency != 2 * CordicIters + 4) begin : g_bad_latency
    $error("nlcwfs_tail: Latency must be 2 * CordicIters + 4 (hls::Params::kTailLatency + 1)");
  end
  if (AmpW + G + 1 < DataW) begin : g_bad_amp
    $error("nlcwfs_tail: the rotation must have at least Data's fraction bits (AmpW + CordicGuard >= DataW - 1)");
  end

  // ------------------------------------------------- per-sample control ----
  // valid_q[k-1]: valid of the sample in stage k (visible in cycle t + k).
  logic [Latency-1:0] valid_q;
  nlcwfs_valid_pipe #(.Depth(Latency)) u_valid (
    .clk_i(clk_i), .rst_ni(rst_ni), .valid_i(valid_i), .valid_o(valid_q)
  );

  // rep: replace inside the window; sup: support. Sampled with the sample.
  logic in_window, rep, sup;
  assign in_window = ({1'b0, row_i} >= crop_lo_i) && ({1'b0, row_i} < crop_hi_i) &&
                  ({1'b0, col_i} >= crop_lo_i) && ({1'b0, col_i} < crop_hi_i);
  assign rep    = (mode_i == 2'd1) && in_window;
  assign sup    = (mode_i == 2'd2);

  // Address and flags to the read cycle t + N + 1 ...
  logic [AddrW-1:0] addr_rd, addr_wr;
  logic             rep_rd, sup_rd;
  nlcwfs_cordic_delay #(
    .Width(AddrW + 2),
    .Depth(N + 1)
  ) u_dly_rd (
    .clk_i,
    .d_i  ({row_i, col_i, rep, sup}),
    .q_o  ({addr_rd, rep_rd, sup_rd})
  );
  // ... the address on to the phase write (t + N + 3), rep to the output
  // stage (t + 2N + 3).
  nlcwfs_cordic_delay #(
    .Width(AddrW),
    .Depth(2)
  ) u_dly_wr (
    .clk_i,
    .d_i  (addr_rd),
    .q_o  (addr_wr)
  );
  logic rep_out;
  nlcwfs_cordic_delay #(
    .Width(1),
    .Depth(N + 2)
  ) u_dly_rep (
    .clk_i,
    .d_i  (rep_rd),
    .q_o  (rep_out)
  );

  // The input sample to the output stage (t + 2N + 3).
  logic [DataW-1:0] u_re, u_im;
  nlcwfs_cordic_delay #(
    .Width(2 * DataW),
    .Depth(2 * N + 3)
  ) u_dly_u (
    .clk_i,
    .d_i  ({x_re_i, x_im_i}),
    .q_o  ({u_re, u_im})
  );

  // ---------------------------------------------------------- vectoring ----
  logic [N*B-1:0] angles;
  nlcwfs_cordic_rom #(
    .Iters     (N),
    .B         (B),
    .CordicFile(CordicFile)
  ) u_rom (
    .angles_o(angles)
  );

  // Stage i + 1's input is xv[i], yv[i], zv[i]; dv[i] is step i's direction.
  logic [Wv-1:0] xv [N+1];
  logic [Wv-1:0] yv [N+1];
  logic [B-1:0]  zv [N+1];
  logic [N-1:0]  dv;
  logic          flip;

  nlcwfs_cordic_norm #(
    .W(DataW),
    .G(G)
  ) u_norm (
    .clk_i,
    .x_i   (x_re_i),
    .y_i   (x_im_i),
    .x_o   (xv[0]),
    .y_o   (yv[0]),
    .flip_o(flip)
  );
  // The angle starts at half a turn when flipped: -2^(B-1) = 2^(B-1) mod 2^B.
  assign zv[0] = {flip, {(B - 1){1'b0}}};

  for (genvar i = 0; i < N; i++) begin : g_vec
    nlcwfs_cordic_vec_stage #(
      .Wv   (Wv),
      .B    (B),
      .Shift(i)
    ) u_stage (
      .clk_i,
      .x_i(xv[i]),
      .y_i(yv[i]),
      .z_i(zv[i]),
      .t_i(angles[i*B+:B]),
      .x_o(xv[i+1]),
      .y_o(yv[i+1]),
      .z_o(zv[i+1]),
      .d_o(dv[i])
    );
  end
  // The vectored magnitude is not used (the tail needs only the directions).
  logic unused_vec;
  assign unused_vec = ^{xv[N], yv[N]};

  // ------------------------------------------------------ memory reads ----
  assign amp_re_o      = valid_q[N] & rep_rd;
  assign amp_addr_o    = addr_rd;
  assign pupil_re_o    = valid_q[N] & sup_rd;
  assign pupil_addr_o  = addr_rd;
  assign phase_re_o    = valid_q[N] & sup_rd;
  assign phase_raddr_o = addr_rd;

  // ------------------------------------- angle, phase write, metric ----
  // Cycle t + N + 2: zv[N] is step N-1's result; the reads' data are here.
  logic              sup_ar;  // sup of the sample now in cycle t + N + 2
  always_ff @(posedge clk_i) begin
    sup_ar <= sup_rd;
  end

  logic [AngleW-1:0] ang, diff;
  if (AngleGuard == 0) begin : g_ang_exact
    assign ang = zv[N];
  end else begin : g_ang_round
    // floor(z / 2^GZ + 1/2) mod 2^AngleW: half up, wraps.
    assign ang = zv[N][B-1:AngleGuard] + AngleW'(zv[N][AngleGuard-1]);
    logic unused_low;
    if (AngleGuard >= 2) begin : g_unused
      assign unused_low = ^zv[N][AngleGuard-2:0];
    end else begin : g_none
      assign unused_low = 1'b0;
    end
  end
  assign diff = ang - phase_rdata_i;  // the exact difference, wrapped to AngleW bits

  logic              upd_q;       // support, valid and on the pupil: write, sum
  logic              sq_v_q;
  logic [AngleW-1:0] ang_q, diff_q;
  logic [2*AngleW-1:0] sq_q;
  logic [63:0]       metric_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      upd_q    <= 1'b0;
      sq_v_q   <= 1'b0;
      metric_q <= '0;
    end else begin
      upd_q  <= valid_q[N+1] & sup_ar & pupil_rdata_i;
      sq_v_q <= upd_q;
      if (clear_i) begin
        metric_q <= '0;
      end else if (sq_v_q) begin
        metric_q <= metric_q + 64'(sq_q);
      end
    end
  end
  always_ff @(posedge clk_i) begin
    ang_q  <= ang;
    diff_q <= diff;
    sq_q   <= $signed(diff_q) * $signed(diff_q);
  end

  assign phase_we_o    = upd_q;
  assign phase_waddr_o = addr_wr;
  assign phase_wdata_o = ang_q;
  assign metric_o      = metric_q;

  // Support outside the pupil: the output is zero (to the output stage).
  logic zero_out;
  nlcwfs_cordic_delay #(
    .Width(1),
    .Depth(N + 1)
  ) u_dly_zero (
    .clk_i,
    .d_i  (sup_ar & ~pupil_rdata_i),
    .q_o  (zero_out)
  );

  // ----------------------------------------------------------- rotation ----
  // Direction bit i is made in cycle t + 2 + i and replayed in t + N + 2 + i.
  logic [N-1:0] dr;
  for (genvar i = 0; i < N; i++) begin : g_dir
    if (N > 1) begin : g_dly
      nlcwfs_cordic_delay #(
        .Width(1),
        .Depth(N - 1)
      ) u_dly_d (
        .clk_i,
        .d_i  (dv[i]),
        .q_o  (dr[i])
      );
    end else begin : g_none
      assign dr[i] = dv[i];
    end
  end
  // The flip, from stage 2 to the negation in cycle t + 2N + 2.
  logic flip_rot;
  nlcwfs_cordic_delay #(
    .Width(1),
    .Depth(2 * N)
  ) u_dly_flip (
    .clk_i,
    .d_i  (flip),
    .q_o  (flip_rot)
  );

  // xr[i], yr[i]: the result of rotation steps 0 .. i-1.
  logic [Wr-1:0] xr [1:N];
  logic [Wr-1:0] yr [1:N];
  // Step 0 from (A << G, 0): r(0, 0) = 0, so x stays and y = +-A << G.
  logic [Wr-1:0] amp_g, xr1_q, yr1_q;
  assign amp_g = Wr'({amp_rdata_i, {G{1'b0}}});
  always_ff @(posedge clk_i) begin
    xr1_q <= amp_g;
    yr1_q <= dr[0] ? amp_g : -amp_g;
  end
  assign xr[1] = xr1_q;
  assign yr[1] = yr1_q;
  for (genvar i = 1; i < N; i++) begin : g_rot
    nlcwfs_cordic_rot_stage #(
      .Wr   (Wr),
      .Shift(i)
    ) u_stage (
      .clk_i,
      .d_i(dr[i]),
      .x_i(xr[i]),
      .y_i(yr[i]),
      .x_o(xr[i+1]),
      .y_o(yr[i+1])
    );
  end
  // Cycle t + 2N + 2: undo the half turn.
  logic [Wr-1:0] xs_q, ys_q;
  always_ff @(posedge clk_i) begin
    xs_q <= flip_rot ? -xr[N] : xr[N];
    ys_q <= flip_rot ? -yr[N] : yr[N];
  end

  // --------------------------------------- conversion, select, output ----
  logic [DataW-1:0] rot_re, rot_im;
  logic [1:0]       sat_rot;
  nlcwfs_round_sat_c #(.InW(Wr), .Drop(RotDrop), .OutW(DataW), .Signed(1'b1)) u_round (
    .x_re_i(xs_q), .x_im_i(ys_q), .y_re_o(rot_re), .y_im_o(rot_im), .sat_cnt_o(sat_rot)
  );

  logic [DataW-1:0] y_re_q, y_im_q;
  logic [1:0]       sat_cnt_q;
  always_ff @(posedge clk_i) begin
    if (rep_out) begin
      y_re_q <= rot_re;
      y_im_q <= rot_im;
    end else if (zero_out) begin
      y_re_q <= '0;
      y_im_q <= '0;
    end else begin
      y_re_q <= u_re;
      y_im_q <= u_im;
    end
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sat_cnt_q <= '0;
    end else begin
      sat_cnt_q <= (valid_q[Latency-2] && rep_out) ? sat_rot : 2'd0;
    end
  end

  assign valid_o   = valid_q[Latency-1];
  assign y_re_o    = y_re_q;
  assign y_im_o    = y_im_q;
  assign sat_cnt_o = sat_cnt_q;
endmodule
