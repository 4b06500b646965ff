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
// With VariantUnits (hls::Params::kVariantUnits, the GS variants of issue 9):
//   replace  the rotation replays the relaxed amplitude R = max(0, y + r
//            (A - y)), y = |u| / K_n, instead of A (hls/relax.hpp); r =
//            relax_i, Q1.16; r = 1 gives A itself
//   support  with pupamp_i, inside the pupil y = cordic_rotate(a0g_i, dirs):
//            a0 along the phase of u (a0g_i = a0 / K_n)
// relax_i, pupamp_i, a0g_i and inv_gain2_i (round(2^18 / K_n^2)) are held
// for a whole pass. Without VariantUnits they are ignored.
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
//   With VariantUnits, RL = 8 cycles between the vectoring and the rotation
//   (every stage from rotation step 0 on is RL later):
//   k = N+3           the magnitude: xv >> (shift + G), rounded half up (0
//                     for the zero pair)
//   k = N+4 .. N+6    y = round(m * inv_gain2) (a 3-register DSP multiply)
//   k = N+7 .. N+9    s = y + r (A - y) (pre-adder, multiply, sum: a DSP)
//   k = N+10          R = s rounded into AmpW bits, 0 if s < 0, saturated
//                     (one event); a0g_i instead for support samples
// Latency = 2 N + 4 + RL = hls::Params::kTailLatency + 1 (the C model's tail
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
  parameter bit          VariantUnits = 1'b0,
  parameter int unsigned RelaxGuard  = 4,
  parameter int unsigned Latency     = 2 * CordicIters + 4 + (VariantUnits ? 8 : 0),
  parameter              CordicFile  = ""  // <cfg>_cordic.mem (untyped: yosys 0.23 has no `parameter string`)
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 clear_i,
  input  logic [1:0]           mode_i,
  input  logic [Log2N:0]       crop_lo_i,
  input  logic [Log2N:0]       crop_hi_i,
  input  logic                 pupamp_i,
  input  logic [16:0]          relax_i,
  input  logic [AmpW-1:0]      a0g_i,
  input  logic [16:0]          inv_gain2_i,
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
  localparam int unsigned RL      = VariantUnits ? 8 : 0;  // hls::Params::kRelaxLatency
  localparam int unsigned SW      = $clog2(DataW);

  if (Latency != 2 * CordicIters + 4 + RL) begin : g_bad_latency
    $error("nlcwfs_tail: Latency must be 2 * CordicIters + 4 (+ 8 with VariantUnits): hls::Params::kTailLatency + 1");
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
    .Depth(N + 2 + RL)
  ) u_dly_rep (
    .clk_i,
    .d_i  (rep_rd),
    .q_o  (rep_out)
  );

  // The input sample to the output stage (t + 2N + 3).
  logic [DataW-1:0] u_re, u_im;
  nlcwfs_cordic_delay #(
    .Width(2 * DataW),
    .Depth(2 * N + 3 + RL)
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
  logic [SW-1:0] nshift;  // the normalising shift and the zero pair, with xv[0]
  logic          nzero;

  nlcwfs_cordic_norm #(
    .W(DataW),
    .G(G)
  ) u_norm (
    .clk_i,
    .x_i   (x_re_i),
    .y_i   (x_im_i),
    .x_o   (xv[0]),
    .y_o   (yv[0]),
    .flip_o(flip),
    .shift_o(nshift),
    .zero_o(nzero)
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
  logic unused_vec;  // y of the last step is never used (nor x without VariantUnits)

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
    .Depth(N + 1 + RL)
  ) u_dly_zero (
    .clk_i,
    .d_i  (sup_ar & ~pupil_rdata_i),
    .q_o  (zero_out)
  );

  // ------------------------------------------- the amplitude to replay ----
  // rot_amp: visible in cycle t + N + 2 + RL, the input of rotation step 0.
  // pup_out, relax_sat_out: with the output stage (t + 2N + 3 + RL).
  logic [AmpW-1:0] rot_amp;
  logic            pup_out, relax_sat_out;
  if (VariantUnits) begin : g_variant
    localparam int unsigned MW   = DataW + 1;        // m >= 0: the magnitude's bits below its sign
    localparam int unsigned YW   = AmpW + RelaxGuard;  // y = |u| / K_n (hls::Params::MagAmp)
    localparam int unsigned DW   = YW + 1;           // A - y, signed
    localparam int unsigned PW   = DW + 18;          // r (17 bits, zero-extended) x (A - y)
    localparam int unsigned SumW = YW + 16 + 2;      // s >= 0 is below 2^(SumW), hls/relax.hpp
    localparam int unsigned SW2  = PW + 2;           // s, signed
    // Cycle t + N + 2 (c0): the shift and the zero flag of this sample.
    logic [SW-1:0] sh_c0;
    logic          zero_c0;
    nlcwfs_cordic_delay #(
      .Width(SW + 1),
      .Depth(N)
    ) u_dly_sh (
      .clk_i,
      .d_i  ({nshift, nzero}),
      .q_o  ({sh_c0, zero_c0})
    );
    // m = xv / 2^(shift + G), rounded half up (fixedpoint/cordic.hpp).
    logic [SW:0]   back;
    logic [Wv-1:0] xsh, xhalf;
    assign back  = (SW + 1)'(sh_c0) + (SW + 1)'(G);
    assign xsh   = xv[N] >> back;
    assign xhalf = xv[N] >> (back - 1'b1);
    logic [MW-1:0] mag_q, mag2_q;
    logic [MW+16:0] p1_q;
    logic [YW-1:0] y_n, y_q, y2_q, y3_q;
    logic          y_sat_unused;
    always_ff @(posedge clk_i) begin
      mag_q  <= zero_c0 ? '0 : MW'(xsh) + MW'(xhalf[0]);  // c0 + 1
      mag2_q <= mag_q;                                     // c0 + 2: multiplier input
      p1_q   <= mag2_q * inv_gain2_i;                      // c0 + 3: product
    end
    // y < 0.86 cannot saturate (hls/relax.hpp): the flag is not an event.
    nlcwfs_round_sat #(.InW(MW + 17), .Drop(DataW - 1 + 18 - YW), .OutW(YW), .Signed(1'b0)) u_round_y (
      .x_i(p1_q), .y_o(y_n), .sat_o(y_sat_unused)
    );
    // A to c0 + 4, beside y.
    logic [AmpW-1:0] amp4;
    nlcwfs_cordic_delay #(
      .Width(AmpW),
      .Depth(4)
    ) u_dly_amp (
      .clk_i,
      .d_i  (amp_rdata_i),
      .q_o  (amp4)
    );
    logic [DW-1:0]  d_q;
    logic [PW-1:0]  p2_q;
    logic [SW2-1:0] s_q;
    always_ff @(posedge clk_i) begin
      y_q  <= y_n;                                                        // c0 + 4
      d_q  <= DW'({amp4, {RelaxGuard{1'b0}}}) - DW'(y_q);                 // c0 + 5: pre-adder
      y2_q <= y_q;
      p2_q <= PW'($signed({1'b0, relax_i}) * $signed(d_q));               // c0 + 6: product
      y3_q <= y2_q;
      s_q  <= SW2'({y3_q, 16'b0}) + {{2{p2_q[PW-1]}}, p2_q};              // c0 + 7: sum
    end
    // R = s rounded into AmpW bits; 0 where s < 0 (the model's max(0, .)).
    logic [SumW-1:0] s_pos;
    logic [AmpW-1:0] r_n;
    logic            r_sat;
    assign s_pos = s_q[SW2-1] ? '0 : s_q[SumW-1:0];
    nlcwfs_round_sat #(.InW(SumW), .Drop(RelaxGuard + 16), .OutW(AmpW), .Signed(1'b0)) u_round_r (
      .x_i(s_pos), .y_o(r_n), .sat_o(r_sat)
    );
    logic sup_7;  // support sample in c0 + 7
    nlcwfs_cordic_delay #(
      .Width(1),
      .Depth(7)
    ) u_dly_sup (
      .clk_i,
      .d_i  (sup_ar),
      .q_o  (sup_7)
    );
    logic [AmpW-1:0] r_q;
    logic            r_sat_q;
    always_ff @(posedge clk_i) begin
      r_q     <= sup_7 ? a0g_i : r_n;  // c0 + 8
      r_sat_q <= r_sat & ~sup_7;
    end
    assign rot_amp = r_q;
    nlcwfs_cordic_delay #(
      .Width(1),
      .Depth(N + 1)
    ) u_dly_rsat (
      .clk_i,
      .d_i  (r_sat_q),
      .q_o  (relax_sat_out)
    );
    nlcwfs_cordic_delay #(
      .Width(1),
      .Depth(N + 1 + RL)
    ) u_dly_pup (
      .clk_i,
      .d_i  (sup_ar & pupil_rdata_i & pupamp_i),
      .q_o  (pup_out)
    );
    logic unused_hi;
    assign unused_hi = ^{xsh[Wv-1:MW], xhalf[Wv-1:1], s_q[SW2-2:SumW], y_sat_unused};
    assign unused_vec = ^{yv[N]};
  end else begin : g_plain
    assign rot_amp       = amp_rdata_i;
    assign pup_out       = 1'b0;
    assign relax_sat_out = 1'b0;
    logic unused_variant;
    assign unused_variant = ^{pupamp_i, relax_i, a0g_i, inv_gain2_i, nshift, nzero};
    assign unused_vec = ^{xv[N], yv[N]};
  end

  // ----------------------------------------------------------- rotation ----
  // Direction bit i is made in cycle t + 2 + i and replayed in t + N + 2 + RL + i.
  logic [N-1:0] dr;
  for (genvar i = 0; i < N; i++) begin : g_dir
    if (N > 1) begin : g_dly
      nlcwfs_cordic_delay #(
        .Width(1),
        .Depth(N - 1 + RL)
      ) u_dly_d (
        .clk_i,
        .d_i  (dv[i]),
        .q_o  (dr[i])
      );
    end else begin : g_none
      assign dr[i] = dv[i];
    end
  end
  // The flip, from stage 2 to the negation in cycle t + 2N + 2 + RL.
  logic flip_rot;
  nlcwfs_cordic_delay #(
    .Width(1),
    .Depth(2 * N + RL)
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
  assign amp_g = Wr'({rot_amp, {G{1'b0}}});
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
  // Cycle t + 2N + 2 + RL: undo the half turn.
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
    if (rep_out || pup_out) begin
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
      sat_cnt_q <= (valid_q[Latency-2] && (rep_out || pup_out)) ? sat_rot + {1'b0, relax_sat_out & rep_out} : 2'd0;
    end
  end

  assign valid_o   = valid_q[Latency-1];
  assign y_re_o    = y_re_q;
  assign y_im_o    = y_im_q;
  assign sat_cnt_o = sat_cnt_q;
endmodule
