// One radix-2 single-path delay-feedback (R2SDF) decimation-in-time stage of
// the inverse FFT: hls::DitStage<P, Stage> (hls/fft.hpp), bit for bit, one
// complex sample per clock, with a valid bit. The input is in bit-reversed
// order; after all stages the output is in natural order.
//
// Stage s pairs samples L = 2^s apart. Position p counts VALID inputs since
// clear_i, mod 2L (SdfStage::process); the first L outputs after clear_i are
// not valid (seen_ < L). Per valid input v at position p:
//   first half  p < L:  emit the stored output of the previous group, store v;
//   second half j = p - L, u = the v stored at position j:
//                       t = v conj(w_j), w_j = W_N^(j 2^(nu-1-s)),
//                       emit Q(u + t), store Q(u - t).
// Q: AP_RND_CONV into the output format, AP_SAT, every event counted
// (fixedpoint/quantise.hpp, docs/numerics.md sections 2, 3), by
// nlcwfs_round_sat.
//
// Formats (hls/params.hpp): input InvData<s> = fixed<DataW, I>, output
// InvData<s+1> = fixed<DataW, I + Grow>; I changes no bit, only Grow does.
//   t = v conj(w)     exact, CoefW - 2 more fraction bits than v (Coef is
//                     fixed<CoefW, 2>)
//   u +- t            exact, one more bit
//   Q(u +- t)         drops CoefW - 2 + Grow bits (Grow bits when w = 1)
// With no growth (the default inverse) no partial sum exceeds the output
// bound N max|x| (hls/fft.hpp); a growth schedule that grows later saturates
// earlier stages, which is counted.
//
// Two structures, chosen by L (cycle schedule of hls/pass.hpp with the C
// model's LatencyLine(kMulLatency) behind each twiddle stage):
//
// * L <= 2 (stages 0 and 1): only conj(W_N^0) = 1 and, at L = 2 and j = 1,
//   conj(W_N^(N/4)) = conj(-i) = +i occur (the generator's words are
//   exactly (1, 0) and (0, -1)). i v = (-v_im, v_re): a swap and a
//   negation, no multiplier. The C model's process() as written; output
//   register visible 1 cycle after the input.
//
// * L >= 4 (twiddle stages): every incoming sample is multiplied by its
//   twiddle in an nlcwfs_cmul3 pipeline (MulLatency registers) IN FRONT of
//   the SDF butterfly, so the multiplier is outside the feedback loop; the
//   position travels with the sample through an equal pipeline, and the
//   butterfly is then exactly the C model's. First-half samples, and j = 0,
//   are multiplied by exactly 1.0 (the twiddle ROM's entry 0, read at address
//   0): the product is v 2^(CoefW-2) exactly, so the stored first-half word
//   is recovered from it bit for bit, and u + t at j = 0 is u + v as in the
//   C model's trivial branch. Output visible 1 + MulLatency cycles after the
//   input. Saturation events are counted when the butterfly rounds (second
//   half), as in the C model.
//
// Memories (twiddle stages): the twiddle ROM is read every clock at the
// position of the NEXT valid input (pos_d), the delay line at the position
// of the sample one pipeline register before the butterfly, so both
// synchronous reads have their word ready when the sample arrives. The line
// write (the butterfly's sample) and read (the next sample) never collide:
// consecutive valid samples differ in position mod L (L >= 2). The line is
// not cleared by clear_i (the first L outputs of a pass are dropped).
//
// clear_i: one-cycle pulse at the start of a pass with nothing in flight;
// valid_i must be low in that cycle (asserted). Resets the positions and the
// "seen L samples" flag (SdfStage::reset()).
//
// Tokens, first_i, first_o: as in nlcwfs_sdf_dif (a valid first_i token
// restarts the group count at position 0; with Tokens = 1 every valid input
// gives a valid output and the L junk outputs after a restart are zero). In
// a twiddle stage the restart travels with the position to the butterfly.
//
// sat_cnt_o: events of this cycle's output register, at most 4 (the output
// and the stored word, both rounded in the second half).
module nlcwfs_sdf_dit #(
  parameter int unsigned Log2N       = 5,
  parameter int unsigned Stage       = 0,
  parameter int unsigned DataW       = 18,
  parameter int unsigned CoefW       = 18,
  parameter bit          Grow        = 1'b0,
  parameter int unsigned MulLatency  = 3,
  parameter bit          Tokens      = 1'b0,
  parameter              TwiddleFile = ""
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             clear_i,
  input  logic             valid_i,
  input  logic             first_i,
  input  logic [DataW-1:0] x_re_i,
  input  logic [DataW-1:0] x_im_i,
  output logic             valid_o,
  output logic             first_o,
  output logic [DataW-1:0] y_re_o,
  output logic [DataW-1:0] y_im_o,
  output logic [2:0]       sat_cnt_o
);
  // Delay length L = 2^Stage; positions 0 .. 2L-1 in PosW bits.
  localparam int unsigned LogL = Stage;
  localparam int unsigned L    = 1 << LogL;
  localparam int unsigned PosW = LogL + 1;
  localparam int unsigned W    = DataW;
  localparam int unsigned G    = Grow ? 1 : 0;  // LSBs the stage drops

  if (Stage >= Log2N) begin : g_bad_stage
    $error("nlcwfs_sdf_dit: Stage = %0d, must be < Log2N = %0d", Stage, Log2N);
  end

`ifndef SYNTHESIS
  // Assertions only once out of reset (inputs may be anything during it).
  logic alive_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) alive_q <= 1'b0;
    else alive_q <= 1'b1;
  end
  always_ff @(posedge clk_i) begin
    assert (!alive_q || !(clear_i && valid_i)) else $error("nlcwfs_sdf_dit: valid_i in the clear_i cycle");
  end
`endif

  // Position of the input stream (the C model's pos_), advanced on valid;
  // a first token is position 0.
  logic [PosW-1:0] pos_q, pos_d, pos_x;
  logic            restart;
  assign restart = valid_i & first_i;
  assign pos_x   = restart ? '0 : pos_q;
  always_comb begin
    pos_d = pos_q;
    if (clear_i) pos_d = '0;
    else if (valid_i) pos_d = pos_x + PosW'(1);
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) pos_q <= '0;
    else pos_q <= pos_d;
  end

  if (L >= 4) begin : g_twiddle
    // ================================================ twiddle stage ====
    localparam int unsigned TW    = W + CoefW + 2;    // t = v conj(w), nlcwfs_cmul3 result
    localparam int unsigned SW    = TW + 1;           // u 2^(CoefW-2) +- t, exact
    localparam int unsigned Sh    = CoefW - 2;        // fraction bits of t beyond v's
    localparam int unsigned Drop  = CoefW - 2 + G;

    // ---- front: twiddle of the next sample, multiply ----
    // Second half j -> W_N^(j 2^(nu-1-s)) (entry j << (nu-1-s); the
    // multiplier conjugates it); first half -> W_N^0 = 1 (entry 0).
    logic [LogL-1:0] tw_idx;
    assign tw_idx = pos_d[PosW-1] ? pos_d[LogL-1:0] : '0;
    logic [CoefW-1:0] tw_re, tw_im;
    nlcwfs_twiddle_rom #(
      .Log2N      (Log2N),
      .CoefW      (CoefW),
      .Shift      (Log2N - 1 - Stage),
      .TwiddleFile(TwiddleFile)
    ) u_rom (
      .clk_i(clk_i),
      .idx_i(tw_idx),
      .re_o (tw_re),
      .im_o (tw_im)
    );

    // The ROM was read for the position after the last sample; a restart
    // puts this one at position 0 instead, a first-half position, whose
    // twiddle is exactly 1 (entry 0: 2^(CoefW-2), 0).
    logic [CoefW-1:0] b_re, b_im;
    assign b_re = restart ? CoefW'(1) << (CoefW - 2) : tw_re;
    assign b_im = restart ? '0 : tw_im;

    logic          b_valid;
    logic [TW-1:0] t_re, t_im;
    nlcwfs_cmul3 #(
      .AW     (W),
      .BW     (CoefW),
      .Latency(MulLatency),
      .ConjB  (1'b1)
    ) u_mul (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(valid_i),
      .a_re_i (x_re_i),
      .a_im_i (x_im_i),
      .b_re_i (b_re),
      .b_im_i (b_im),
      .valid_o(b_valid),
      .p_re_o (t_re),
      .p_im_o (t_im)
    );

    // The position and the restart alongside the product (the valid bit is
    // the multiplier's).
    logic [PosW:0] tag_q [MulLatency];
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        for (int unsigned i = 0; i < MulLatency; i++) tag_q[i] <= '0;
      end else begin
        tag_q[0] <= {restart, pos_x};
        for (int unsigned i = 1; i < MulLatency; i++) tag_q[i] <= tag_q[i-1];
      end
    end

    // ---- butterfly (the C model's SdfStage + DitStage::butterfly) ----
    logic            b_second, b_restart;
    logic [LogL-1:0] b_addr, next_addr;
    assign b_restart = tag_q[MulLatency-1][PosW];
    assign b_second  = tag_q[MulLatency-1][PosW-1];
    assign b_addr    = tag_q[MulLatency-1][LogL-1:0];
    assign next_addr = tag_q[MulLatency-2][LogL-1:0];  // the sample at the butterfly next cycle

    logic primed_q, primed_x;  // seen_ >= L (primed_x: for this sample, after a restart)
    assign primed_x = b_restart ? 1'b0 : primed_q;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) primed_q <= 1'b0;
      else if (clear_i) primed_q <= 1'b0;
      else if (b_valid) primed_q <= primed_x | b_second;
    end
    logic junk, zero;  // a first-half output before L were seen; emitted as zero in token mode
    assign junk = ~(b_second | primed_x);
    assign zero = Tokens & junk;
    // first_o: the first second-half output after a restart (its tag is the
    // first token's), not any after clear_i.
    logic pend_q;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) pend_q <= 1'b0;
      else if (clear_i) pend_q <= 1'b0;
      else if (b_valid) pend_q <= (b_restart | pend_q) & ~b_second;
    end

    // First half: v = t / 2^Sh exactly (t = v * 1.0).
    logic [W-1:0] v_re, v_im;
    assign v_re = t_re[Sh+W-1:Sh];
    assign v_im = t_im[Sh+W-1:Sh];

    // Delay line {re, im}, W bits each: v in the first half, Q(u - t) in the second.
    logic [2*W-1:0] line_q [L];
    logic [2*W-1:0] rd_q, wr_data;

    logic signed [SW-1:0] uu_re, uu_im, tt_re, tt_im, s_re, s_im, d_re, d_im;
    assign uu_re = $signed({{(SW - W - Sh){rd_q[2*W-1]}}, rd_q[2*W-1:W], {Sh{1'b0}}});
    assign uu_im = $signed({{(SW - W - Sh){rd_q[W-1]}}, rd_q[W-1:0], {Sh{1'b0}}});
    assign tt_re = $signed({t_re[TW-1], t_re});
    assign tt_im = $signed({t_im[TW-1], t_im});
    assign s_re  = uu_re + tt_re;
    assign s_im  = uu_im + tt_im;
    assign d_re  = uu_re - tt_re;
    assign d_im  = uu_im - tt_im;

    // Unsigned copies for the port connections (yosys 0.23 asserts on a
    // $unsigned() of a signed wire in a port connection).
    logic [SW-1:0] s_re_u, s_im_u, d_re_u, d_im_u;
    assign s_re_u = s_re;
    assign s_im_u = s_im;
    assign d_re_u = d_re;
    assign d_im_u = d_im;

    logic [W-1:0] y_re, y_im, st_re, st_im;
    logic         s_yre, s_yim, s_sre, s_sim;
    nlcwfs_round_sat #(.InW(SW), .Drop(Drop), .OutW(W), .Signed(1'b1)) u_q_yre (
      .x_i(s_re_u), .y_o(y_re), .sat_o(s_yre)
    );
    nlcwfs_round_sat #(.InW(SW), .Drop(Drop), .OutW(W), .Signed(1'b1)) u_q_yim (
      .x_i(s_im_u), .y_o(y_im), .sat_o(s_yim)
    );
    nlcwfs_round_sat #(.InW(SW), .Drop(Drop), .OutW(W), .Signed(1'b1)) u_q_sre (
      .x_i(d_re_u), .y_o(st_re), .sat_o(s_sre)
    );
    nlcwfs_round_sat #(.InW(SW), .Drop(Drop), .OutW(W), .Signed(1'b1)) u_q_sim (
      .x_i(d_im_u), .y_o(st_im), .sat_o(s_sim)
    );

    assign wr_data = b_second ? {st_re, st_im} : {v_re, v_im};
    always_ff @(posedge clk_i) begin
      if (b_valid) line_q[b_addr] <= wr_data;
      rd_q <= line_q[next_addr];
    end

`ifndef SYNTHESIS
    // A first-half product is v * 1.0 exactly: the ROM's entry 0 is (1, 0).
    always_ff @(posedge clk_i) begin
      if (alive_q && b_valid && !b_second) begin
        assert (t_re == {{(TW - W - Sh){v_re[W-1]}}, v_re, {Sh{1'b0}}} &&
                t_im == {{(TW - W - Sh){v_im[W-1]}}, v_im, {Sh{1'b0}}})
        else $error("nlcwfs_sdf_dit: first-half product is not v * 1.0 (twiddle entry 0 is not exactly 1)");
      end
    end
`endif

    logic [2:0] sat_now;
    assign sat_now = 3'({2'b00, s_yre} + {2'b00, s_yim} + {2'b00, s_sre} + {2'b00, s_sim});

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_o   <= 1'b0;
        first_o   <= 1'b0;
        y_re_o    <= '0;
        y_im_o    <= '0;
        sat_cnt_o <= '0;
      end else begin
        valid_o   <= b_valid & (Tokens | ~junk);
        first_o   <= b_valid & b_second & (b_restart | pend_q);
        y_re_o    <= b_second ? y_re : zero ? '0 : rd_q[2*W-1:W];
        y_im_o    <= b_second ? y_im : zero ? '0 : rd_q[W-1:0];
        sat_cnt_o <= (b_valid & b_second) ? sat_now : 3'd0;
      end
    end

  end else begin : g_trivial
    // ================================================ trivial stage ====
    logic second;
    assign second = pos_x[PosW-1];

    logic primed_q, primed_x;  // seen_ >= L (primed_x: for this sample, after a restart)
    assign primed_x = restart ? 1'b0 : primed_q;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) primed_q <= 1'b0;
      else if (clear_i) primed_q <= 1'b0;
      else if (valid_i) primed_q <= primed_x | second;
    end
    logic junk, zero;  // a first-half output before L were seen; emitted as zero in token mode
    assign junk = ~(second | primed_x);
    assign zero = Tokens & junk;
    logic pend_q;  // first_o, as in the twiddle stage
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) pend_q <= 1'b0;
      else if (clear_i) pend_q <= 1'b0;
      else if (valid_i) pend_q <= (restart | pend_q) & ~second;
    end

    // Delay line of L <= 2 words: v in the first half, Q(u - t) in the second.
    logic [2*W-1:0] line_q [L];
    logic [2*W-1:0] rd;
    logic [2*W-1:0] st_word;
    logic           j1;  // L = 2 and j = 1: conj(w) = +i
    if (L == 2) begin : g_l2
      assign rd = line_q[pos_x[0]];
      assign j1 = pos_x[0];
      always_ff @(posedge clk_i) begin
        if (valid_i) line_q[pos_x[0]] <= second ? st_word : {x_re_i, x_im_i};
      end
    end else begin : g_l1
      assign rd = line_q[0];
      assign j1 = 1'b0;
      always_ff @(posedge clk_i) begin
        if (valid_i) line_q[0] <= second ? st_word : {x_re_i, x_im_i};
      end
    end

    // t = v (w = 1) or i v = (-v_im, v_re): W + 1 bits. u +- t: W + 2 bits.
    logic signed [W:0]   vr, vi, t_re, t_im;
    logic signed [W+1:0] u_re, u_im, tr_x, ti_x, s_re, s_im, d_re, d_im;
    assign vr   = $signed({x_re_i[W-1], x_re_i});
    assign vi   = $signed({x_im_i[W-1], x_im_i});
    assign t_re = j1 ? -vi : vr;
    assign t_im = j1 ? vr : vi;
    assign u_re = $signed({{2{rd[2*W-1]}}, rd[2*W-1:W]});
    assign u_im = $signed({{2{rd[W-1]}}, rd[W-1:0]});
    assign tr_x = $signed({t_re[W], t_re});
    assign ti_x = $signed({t_im[W], t_im});
    assign s_re = u_re + tr_x;
    assign s_im = u_im + ti_x;
    assign d_re = u_re - tr_x;
    assign d_im = u_im - ti_x;

    // Unsigned copies for the port connections (yosys 0.23, as above).
    logic [W+1:0] s_re_u, s_im_u, d_re_u, d_im_u;
    assign s_re_u = s_re;
    assign s_im_u = s_im;
    assign d_re_u = d_re;
    assign d_im_u = d_im;

    logic [W-1:0] y_re, y_im, st_re, st_im;
    logic         s_yre, s_yim, s_sre, s_sim;
    nlcwfs_round_sat #(.InW(W + 2), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_yre (
      .x_i(s_re_u), .y_o(y_re), .sat_o(s_yre)
    );
    nlcwfs_round_sat #(.InW(W + 2), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_yim (
      .x_i(s_im_u), .y_o(y_im), .sat_o(s_yim)
    );
    nlcwfs_round_sat #(.InW(W + 2), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_sre (
      .x_i(d_re_u), .y_o(st_re), .sat_o(s_sre)
    );
    nlcwfs_round_sat #(.InW(W + 2), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_sim (
      .x_i(d_im_u), .y_o(st_im), .sat_o(s_sim)
    );
    assign st_word = {st_re, st_im};

    logic [2:0] sat_now;
    assign sat_now = 3'({2'b00, s_yre} + {2'b00, s_yim} + {2'b00, s_sre} + {2'b00, s_sim});

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_o   <= 1'b0;
        first_o   <= 1'b0;
        y_re_o    <= '0;
        y_im_o    <= '0;
        sat_cnt_o <= '0;
      end else begin
        valid_o   <= valid_i & (Tokens | ~junk);
        first_o   <= valid_i & second & (restart | pend_q);
        y_re_o    <= second ? y_re : zero ? '0 : rd[2*W-1:W];
        y_im_o    <= second ? y_im : zero ? '0 : rd[W-1:0];
        sat_cnt_o <= (valid_i & second) ? sat_now : 3'd0;
      end
    end
  end
endmodule
