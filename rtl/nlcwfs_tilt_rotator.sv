// The tilt start's rotator, one per lane (hls/tilt.hpp tilt_sample;
// docs/architecture.md section 4, "The tilt start"): in the frame's first
// pass the reader's samples go through it instead of straight to the FFT.
// A pupil pixel (row r, column c) becomes a0g rotated by the angle
//     g_x (c - N/2) + g_y (r - N/2)     (turns, 32 fraction bits, mod 1)
// rounded half up to B = AngleW + AngleGuard bits, by CORDIC in rotation
// mode: the half-turn pre-rotation outside a quarter turn (the angle's top
// bit inverted), then step i turns counter-clockwise while z >= 0 and takes
// atan(2^-i) off z (fx::cordic_directions_of), replayed on (a0g << G, 0) as
// in the tail (fx::cordic_rotate), for I = CordicIters / 2 steps
// (hls::Params::kTiltIters: a start's angle to 0.0012 turn). Outside the
// pupil, and for the flush tokens, 0.
//
// The angle without a multiplier: the first pass reads lane Lane's rows
// Lane, Lane + Lanes, ... in order, columns 0 .. N - 1 each, so a row base
// (the angle at column 0: -(g_x + g_y) N/2 + Lane g_y at clear_i, + Lanes g_y
// a row) and a running angle (+ g_x a column) give every pixel's, modulo
// 2^32 the same word as the C model's products.
//
// Pipeline, inputs visible in cycle t (the reader's data cycle):
//   t + 1          the pixel's angle (32 bits)
//   t + 2          their sum, rounded to B bits; the flip; z, x = a0g << G, y = 0
//   t + 3 .. t + N + 2   rotation steps i = 0 .. N - 1 (N = I here)
//   t + N + 3      negated back if flipped
//   t + N + 4      AP_RND_CONV / AP_SAT into Data (nlcwfs_round_sat_c): the
//                  outputs, Latency = N + 4 = hls::Params::kTiltLatency
// sat_o counts the conversion's saturation events (0..2) of a pupil pixel
// with its output, as the C model counts them (never seen: |a0| < 1/2).
module nlcwfs_tilt_rotator #(
  parameter int unsigned Log2N       = 7,
  parameter int unsigned Lanes       = 1,
  parameter int unsigned Lane        = 0,   // this rotator's lane
  parameter int unsigned DataW       = 18,
  parameter int unsigned AmpW        = 17,
  parameter int unsigned CordicIters = 16,
  parameter int unsigned CordicGuard = 4,
  parameter int unsigned AngleW      = 16,
  parameter int unsigned AngleGuard  = 4,
  parameter              CordicFile  = ""
) (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,  // the pass's first cycle, before its first pixel
  input  logic               valid_i,  // a token
  input  logic               pixel_i,  // ... a pixel (not flush)
  input  logic               pupil_i,  // ... inside the pupil
  input  logic [Log2N-1:0]   col_i,
  input  logic [31:0]        gx_i,     // slopes, held for the pass (rtl/nlcwfs_tilt_slope.sv)
  input  logic [31:0]        gy_i,
  input  logic [AmpW-1:0]    a0g_i,    // a0 / K_n, held
  output logic               valid_o,
  output logic [DataW-1:0]   re_o,
  output logic [DataW-1:0]   im_o,
  output logic [1:0]         sat_o
);
  localparam int unsigned N       = CordicIters / 2 >= 1 ? CordicIters / 2 : 1;  // hls::Params::kTiltIters
  localparam int unsigned G       = CordicGuard;
  localparam int unsigned B       = AngleW + AngleGuard;
  localparam int unsigned Wr      = AmpW + 1 + G + 2;     // as the tail's rotation (fixedpoint/cordic.hpp)
  localparam int unsigned RotDrop = AmpW + G + 1 - DataW;
  localparam int unsigned Latency = N + 4;
  localparam int unsigned Drop    = 32 - B;               // angle bits below the table's LSB

  logic [CordicIters*B-1:0] angles;  // the first N are used
  nlcwfs_cordic_rom #(
    .Iters     (CordicIters),
    .B         (B),
    .CordicFile(CordicFile)
  ) u_rom (
    .angles_o(angles)
  );

  // The valid bits and the "rotate" flag (a pupil pixel) along the pipeline.
  logic [Latency-1:0] valid_q, rot_q;
  nlcwfs_valid_pipe #(.Depth(Latency)) u_valid (.clk_i, .rst_ni, .valid_i(valid_i), .valid_o(valid_q));
  nlcwfs_valid_pipe #(.Depth(Latency)) u_rot (.clk_i, .rst_ni, .valid_i(valid_i && pixel_i && pupil_i),
                                              .valid_o(rot_q));

  // ---- t + 1: the pixel's angle, modulo 2^32 ----
  localparam int unsigned Log2L = $clog2(Lanes);
  logic [31:0] lane_gy;  // Lane g_y, by its set bits
  always_comb begin
    lane_gy = '0;
    for (int unsigned b = 0; b < 5; b++)
      if (((Lane >> b) & 1) != 0) lane_gy = lane_gy + (gy_i << b);
  end
  logic [31:0] row_base_q, run_q, angle_now, angle_q;
  logic        row_start;
  assign row_start = col_i == '0;
  assign angle_now = row_start ? row_base_q : run_q;
  always_ff @(posedge clk_i) begin
    if (clear_i) begin
      row_base_q <= lane_gy - (gx_i << (Log2N - 1)) - (gy_i << (Log2N - 1));
    end else if (valid_i && pixel_i) begin
      run_q <= angle_now + gx_i;
      if (row_start) row_base_q <= row_base_q + (gy_i << Log2L);
    end
    angle_q <= angle_now;
  end

  // ---- t + 2: the angle rounded to B bits, the half turn, the start ----
  logic [31:0]  angle;
  logic [B-1:0] rounded;
  logic         flip;
  assign angle   = angle_q;
  assign rounded = angle[31-:B] + B'(angle[Drop-1]);  // wraps mod one turn, as the model's mask
  assign flip    = rounded[B-1] != rounded[B-2];      // outside [-1/4, 1/4): z -= half a turn
  logic [B-1:0]  z_q  [0:N];
  logic [Wr-1:0] xr_q [0:N];
  logic [Wr-1:0] yr_q [0:N];
  always_ff @(posedge clk_i) begin
    z_q[0]  <= {rounded[B-1] ^ flip, rounded[B-2:0]};
    xr_q[0] <= Wr'({a0g_i, {G{1'b0}}});
    yr_q[0] <= '0;
  end
  logic [Latency-1:0] flip_q;
  nlcwfs_valid_pipe #(.Depth(Latency)) u_flip (.clk_i, .rst_ni, .valid_i(flip), .valid_o(flip_q));

  // ---- t + 3 .. t + N + 2: the rotation steps, each choosing its direction from z ----
  for (genvar i = 0; i < N; i++) begin : g_step
    logic d;
    assign d = !z_q[i][B-1];  // z >= 0: counter-clockwise
    nlcwfs_cordic_rot_stage #(
      .Wr   (Wr),
      .Shift(i)
    ) u_stage (
      .clk_i,
      .d_i(d),
      .x_i(xr_q[i]),
      .y_i(yr_q[i]),
      .x_o(xr_q[i+1]),
      .y_o(yr_q[i+1])
    );
    always_ff @(posedge clk_i) z_q[i+1] <= d ? z_q[i] - angles[i*B+:B] : z_q[i] + angles[i*B+:B];
  end
  logic unused_z;
  assign unused_z = ^{z_q[N], angles[CordicIters*B-1:N*B]};

  // ---- t + N + 3: undo the half turn ----
  logic [Wr-1:0] xs_q, ys_q;
  always_ff @(posedge clk_i) begin
    // flip_q[k] is the flip of the sample k + 1 registers behind stage t + 1:
    // the sample now leaving step N - 1 took its flip at t + 1, N + 1 edges ago.
    xs_q <= flip_q[N] ? -xr_q[N] : xr_q[N];
    ys_q <= flip_q[N] ? -yr_q[N] : yr_q[N];
  end

  // ---- t + N + 4: into Data; 0 off the pupil and for flush tokens ----
  logic [DataW-1:0] c_re, c_im;
  logic [1:0]       c_sat;
  nlcwfs_round_sat_c #(.InW(Wr), .Drop(RotDrop), .OutW(DataW), .Signed(1'b1)) u_round (
    .x_re_i(xs_q), .x_im_i(ys_q), .y_re_o(c_re), .y_im_o(c_im), .sat_cnt_o(c_sat)
  );
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      re_o  <= '0;
      im_o  <= '0;
      sat_o <= '0;
    end else begin
      re_o  <= rot_q[Latency-2] ? c_re : '0;
      im_o  <= rot_q[Latency-2] ? c_im : '0;
      sat_o <= rot_q[Latency-2] ? c_sat : 2'd0;
    end
  end
  assign valid_o = valid_q[Latency-1];
  logic unused_taps;
  assign unused_taps = ^{valid_q[Latency-2:0], rot_q[Latency-1], rot_q[Latency-3:0], flip_q[Latency-1:N+1],
                         flip_q[N-1:0]};
endmodule
