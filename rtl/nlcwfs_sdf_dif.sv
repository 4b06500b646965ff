// One radix-2 single-path delay-feedback (R2SDF) decimation-in-frequency
// stage of the forward FFT: hls::DifStage<P, Stage> (hls/fft.hpp), bit for
// bit, one complex sample per clock, with a valid bit.
//
// Stage s pairs samples L = N / 2^(s+1) apart. Position p counts VALID
// inputs since clear_i, mod 2L (the C model's pos_, SdfStage::process); the
// first L outputs after clear_i are not valid (its seen_ < L), so downstream
// stages see that gap. Per valid input x at position p:
//   first half  p < L:  emit the stored difference output of the previous
//                       group, store x;
//   second half j = p - L, u = the x stored at position j, v = x:
//                       emit Q(u + v), store the difference.
// Q is the stage's one rounding: AP_RND_CONV into the output format, AP_SAT,
// every event counted (fixedpoint/quantise.hpp, docs/numerics.md sections 2,
// 3); nlcwfs_round_sat implements it.
//
// Formats (hls/params.hpp, docs/numerics.md "hls/ datapath"): input
// FwdData<s> = fixed<DataW, I>, output FwdData<s+1> = fixed<DataW, I + Grow>.
// The binary point I never changes a bit of the datapath; only Grow does:
//   u +- v            fixed<DataW+1, I+1>, exact (same LSB, one more bit)
//   (u - v) w         w = W_N^(j 2^s) in fixed<CoefW, 2>: exact product with
//                     CoefW - 2 more fraction bits than u - v
//   Q(u + v)          drops Grow bits       (Grow = 1: the "1/2 per stage")
//   Q((u - v) w)      drops CoefW - 2 + Grow bits
// Grow = 1 does not overflow for inputs within half the range (hls/fft.hpp);
// at full scale it can: (max - min) / 2 is max + 1/2 LSB, which rounds to
// the even max + 1 and saturates, and a rotation raises a part by up to
// sqrt(2). Grow = 0 keeps the LSB and saturates sooner. Every event counts.
//
// Two structures, chosen by L (the cycle schedule of hls/pass.hpp with the
// C model's LatencyLine(kMulLatency) behind each twiddle stage):
//
// * L <= 2 (the last two stages): only w = W_N^0 = 1 and, at L = 2 and j = 1,
//   w = W_N^(N/4) = -i occur (the generator's words are exactly (1, 0) and
//   (0, -1): cos(pi/2) rounds to 0). (d_re + i d_im)(-i) = d_im - i d_re: a
//   swap and a negation, no multiplier. Exactly the C model's process():
//   the stored word is Q(d w), counted at store time; output register
//   visible 1 cycle after the input.
//
// * L >= 4 (twiddle stages): the multiplier is kept out of the SDF feedback
//   loop without changing a bit. The delay line stores d = u - v EXACTLY
//   (DataW + 1 bits per part, a first-half word is x sign-extended), and in
//   the first half of the next group the stage emits Q(d w_p), p = the
//   position, which is the j at which d was stored: the C model stores
//   Q(d w_j) and emits it at the same position, so the value is the same.
//   The multiplier (nlcwfs_cmul3, MulLatency registers) then sits on the
//   output side. The second half's Q(u + v) goes through the same
//   multiplier times exactly 1.0 (the twiddle ROM's entry 0, read at address
//   0 in the second half): (u + v) 2^(CoefW-2) rounded with CoefW - 2 + Grow
//   dropped bits is Q(u + v) exactly, the same latency for both halves, and
//   no separate delay or second rounding unit. j = 0 multiplies by the same
//   exact 1.0 (the C model skips that multiply; same value). Output visible
//   1 + MulLatency cycles after the input.
//   A dropped first-half output (the first L of a pass) is not valid in the
//   multiplier either, so its stale operands are never checked or counted.
//   Saturation events of the first-half outputs are counted when they are
//   emitted, and only for valid outputs, where the C model counts them when
//   it stores them. Over a pass the totals agree: a pass (hls/pass.hpp)
//   feeds every stage whole groups of 2L meaningful samples and then at
//   least L zeros (the flush), so every stored difference of meaningful data
//   is emitted in the next first half, which is always valid; what is stored
//   and never emitted, or emitted in the first L (dropped) outputs of the
//   next pass, was computed from zeros, and zero never saturates. The
//   second-half outputs are always valid and counted as in the C model.
//
// Delay line (twiddle stages): L words, read every clock at the position
// of the NEXT valid sample (pos_d) so that the synchronous read (BRAM or
// LUTRAM) has its word ready when the sample arrives; the write of the
// current sample goes to its position pos_x. The two never collide: with a
// valid sample pos_d = pos_x + 1 (mod L, L >= 2), without one nothing is
// written. The
// twiddle ROM is read the same way. The contents are not cleared by clear_i
// (the C model does not clear them either; the first L outputs are dropped).
//
// clear_i: one-cycle pulse at the start of a pass with nothing in flight;
// valid_i must be low in that cycle (asserted). It resets the position and
// the "seen L samples" flag (SdfStage::reset()).
//
// Tokens (docs/architecture.md, "Overlapped passes"; the C model's tagged
// SdfStage::process): a valid input with first_i restarts the group count
// as the C model's `first` tag does (the token itself is position 0), so the
// next pass may follow the one before after any gap of at least L tokens,
// with no clear_i. With Tokens = 1 the stage is a pure delay of tokens: every
// valid input gives a valid output, and the first L outputs after a restart
// (junk: the line may still hold words of the pass before) are zero and
// count no saturation. With Tokens = 0 they are not valid, as after clear_i.
// first_o marks the pass's first real output (its first second-half sum,
// the C model's first-tagged output) in either mode.
//
// sat_cnt_o: events of this cycle's output register: at most 2 in a twiddle
// stage (one complex rounding per output), at most 4 in a trivial stage (the
// output and the stored word, both rounded in the second half).
module nlcwfs_sdf_dif #(
  parameter int unsigned Log2N       = 5,
  parameter int unsigned Stage       = 0,
  parameter int unsigned DataW       = 18,
  parameter int unsigned CoefW       = 18,
  parameter bit          Grow        = 1'b1,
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
  // Delay length L = N >> (Stage + 1) = 2^LogL; positions 0 .. 2L-1 in PosW bits.
  localparam int unsigned LogL = Log2N - 1 - Stage;
  localparam int unsigned L    = 1 << LogL;
  localparam int unsigned PosW = LogL + 1;
  localparam int unsigned W    = DataW;
  localparam int unsigned G    = Grow ? 1 : 0;  // LSBs the stage drops (integer bits it grows)

  if (Stage >= Log2N) begin : g_bad_stage
    $error("nlcwfs_sdf_dif: Stage = %0d, must be < Log2N = %0d", Stage, Log2N);
  end

`ifndef SYNTHESIS
  // Assertions only once out of reset (inputs may be anything during it).
  logic alive_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) alive_q <= 1'b0;
    else alive_q <= 1'b1;
  end
  always_ff @(posedge clk_i) begin
    assert (!alive_q || !(clear_i && valid_i)) else $error("nlcwfs_sdf_dif: valid_i in the clear_i cycle");
  end
`endif

  // ---- position and "seen L" (SdfStage::pos_, seen_ >= L) ----
  // A first token is processed at position 0 with nothing seen (the C
  // model resets before it processes the token).
  logic [PosW-1:0] pos_q, pos_d, pos_x;
  logic            primed_q, primed_d, primed_x;  // seen_ >= L: a second-half sample has been processed
  logic            restart, second;               // second: pos_x >= L
  logic            junk, first_in;
  assign restart  = valid_i & first_i;
  assign pos_x    = restart ? '0 : pos_q;
  assign primed_x = restart ? 1'b0 : primed_q;
  assign second   = pos_x[PosW-1];
  assign junk     = ~(second | primed_x);      // a first-half output before L were seen
  logic zero;  // junk is emitted as zero in token mode (back to back it is not valid)
  assign zero     = Tokens & junk;
  // first_o: the output of the first second-half sample after a restart,
  // whose tag is the first token's (not any output after clear_i: junk may
  // reach a stage before the first token does).
  logic pend_q;
  assign first_in = valid_i & second & (restart | pend_q);
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) pend_q <= 1'b0;
    else if (clear_i) pend_q <= 1'b0;
    else if (valid_i) pend_q <= (restart | pend_q) & ~second;
  end

  always_comb begin
    pos_d    = pos_q;
    primed_d = primed_q;
    if (clear_i) begin
      pos_d    = '0;
      primed_d = 1'b0;
    end else if (valid_i) begin
      pos_d    = pos_x + PosW'(1);
      primed_d = primed_x | second;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pos_q    <= '0;
      primed_q <= 1'b0;
    end else begin
      pos_q    <= pos_d;
      primed_q <= primed_d;
    end
  end

  // Inputs sign-extended by one bit (the exact sum/difference width).
  logic signed [W:0] xr, xi;
  assign xr = $signed({x_re_i[W-1], x_re_i});
  assign xi = $signed({x_im_i[W-1], x_im_i});

  if (L >= 4) begin : g_twiddle
    // ================================================ twiddle stage ====
    localparam int unsigned LW   = W + 1;             // exact u - v, per part
    localparam int unsigned ProdW = LW + CoefW + 2;   // nlcwfs_cmul3 result
    localparam int unsigned Drop  = CoefW - 2 + G;    // product LSB -> output LSB

    // Delay line: {re, im}, LW bits each. First half: x (sign-extended);
    // second half: d = u - v exact.
    logic [2*LW-1:0] line_q [L];
    logic [2*LW-1:0] rd_q, wr_data;
    logic signed [LW-1:0] rd_re, rd_im, sum_re, sum_im, dif_re, dif_im;
    assign rd_re  = $signed(rd_q[2*LW-1:LW]);
    assign rd_im  = $signed(rd_q[LW-1:0]);
    // Second half: rd holds u (a W-bit input word), so u +- v fits LW bits.
    assign sum_re = rd_re + xr;
    assign sum_im = rd_im + xi;
    assign dif_re = rd_re - xr;
    assign dif_im = rd_im - xi;
    assign wr_data = second ? {$unsigned(dif_re), $unsigned(dif_im)} : {$unsigned(xr), $unsigned(xi)};

    always_ff @(posedge clk_i) begin
      if (valid_i) line_q[pos_x[LogL-1:0]] <= wr_data;
      rd_q <= line_q[pos_d[LogL-1:0]];
    end

    // Twiddle of the next sample: first half p -> W_N^(p 2^s) (entry p << s),
    // second half -> W_N^0 = 1 (entry 0).
    logic [LogL-1:0] tw_idx;
    assign tw_idx = pos_d[PosW-1] ? '0 : pos_d[LogL-1:0];
    logic [CoefW-1:0] tw_re, tw_im;
    nlcwfs_twiddle_rom #(
      .Log2N      (Log2N),
      .CoefW      (CoefW),
      .Shift      (Stage),
      .TwiddleFile(TwiddleFile)
    ) u_rom (
      .clk_i(clk_i),
      .idx_i(tw_idx),
      .re_o (tw_re),
      .im_o (tw_im)
    );

    // Multiplier operand: first half the stored difference, second half u + v;
    // a junk token's is zero, so its product is zero and never saturates.
    logic [LW-1:0] a_re, a_im;
    assign a_re = zero ? '0 : second ? $unsigned(sum_re) : $unsigned(rd_re);
    assign a_im = zero ? '0 : second ? $unsigned(sum_im) : $unsigned(rd_im);

    // Output valid (every token with Tokens; else second half always, first
    // half once L samples were seen) travels with the product, and so does
    // first_o.
    logic v_in, v_mul;
    assign v_in = valid_i & (Tokens | ~junk);
    logic [MulLatency-1:0] first_pipe;
    nlcwfs_valid_pipe #(.Depth(MulLatency)) u_first_pipe (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(first_in),
      .valid_o(first_pipe)
    );

    logic [ProdW-1:0] p_re, p_im;
    nlcwfs_cmul3 #(
      .AW     (LW),
      .BW     (CoefW),
      .Latency(MulLatency),
      .ConjB  (1'b0)
    ) u_mul (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(v_in),
      .a_re_i (a_re),
      .a_im_i (a_im),
      .b_re_i (tw_re),
      .b_im_i (tw_im),
      .valid_o(v_mul),
      .p_re_o (p_re),
      .p_im_o (p_im)
    );

    logic [W-1:0] q_re, q_im;
    logic         s_re, s_im;
    nlcwfs_round_sat #(.InW(ProdW), .Drop(Drop), .OutW(W), .Signed(1'b1)) u_q_re (
      .x_i(p_re), .y_o(q_re), .sat_o(s_re)
    );
    nlcwfs_round_sat #(.InW(ProdW), .Drop(Drop), .OutW(W), .Signed(1'b1)) u_q_im (
      .x_i(p_im), .y_o(q_im), .sat_o(s_im)
    );

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_o   <= 1'b0;
        first_o   <= 1'b0;
        y_re_o    <= '0;
        y_im_o    <= '0;
        sat_cnt_o <= '0;
      end else begin
        valid_o   <= v_mul;
        first_o   <= first_pipe[MulLatency-1];
        y_re_o    <= q_re;
        y_im_o    <= q_im;
        sat_cnt_o <= v_mul ? 3'({1'b0, s_re} + {1'b0, s_im}) : 3'd0;
      end
    end

  end else begin : g_trivial
    // ================================================ trivial stage ====
    // Delay line of L <= 2 words of the stage's W-bit words: x in the first
    // half, the stored output Q(d w) in the second.
    logic [2*W-1:0] line_q [L];
    logic [2*W-1:0] rd;
    logic [2*W-1:0] st_word;  // Q(d w), the word stored in the second half
    logic           j1;       // L = 2 and j = 1: w = -i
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

    logic signed [W:0] u_re, u_im, sum_re, sum_im, dif_re, dif_im;
    assign u_re   = $signed({rd[2*W-1], rd[2*W-1:W]});
    assign u_im   = $signed({rd[W-1], rd[W-1:0]});
    assign sum_re = u_re + xr;
    assign sum_im = u_im + xi;
    assign dif_re = u_re - xr;
    assign dif_im = u_im - xi;

    // d w: w = 1 -> (d_re, d_im); w = -i -> (d_im, -d_re). W + 2 bits
    // (the negation of the most negative d_re needs one).
    logic signed [W+1:0] st_re_x, st_im_x, dif_re_x, dif_im_x;
    assign dif_re_x = $signed({dif_re[W], dif_re});
    assign dif_im_x = $signed({dif_im[W], dif_im});
    assign st_re_x  = j1 ? dif_im_x : dif_re_x;
    assign st_im_x  = j1 ? -dif_re_x : dif_im_x;

    // Unsigned copies for the port connections (yosys 0.23 asserts on a
    // $unsigned() of a signed wire in a port connection).
    logic [W:0]   sum_re_u, sum_im_u;
    logic [W+1:0] st_re_u, st_im_u;
    assign sum_re_u = sum_re;
    assign sum_im_u = sum_im;
    assign st_re_u  = st_re_x;
    assign st_im_u  = st_im_x;

    logic [W-1:0] y_re, y_im, st_re, st_im;
    logic         s_yre, s_yim, s_sre, s_sim;
    nlcwfs_round_sat #(.InW(W + 1), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_yre (
      .x_i(sum_re_u), .y_o(y_re), .sat_o(s_yre)
    );
    nlcwfs_round_sat #(.InW(W + 1), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_yim (
      .x_i(sum_im_u), .y_o(y_im), .sat_o(s_yim)
    );
    nlcwfs_round_sat #(.InW(W + 2), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_sre (
      .x_i(st_re_u), .y_o(st_re), .sat_o(s_sre)
    );
    nlcwfs_round_sat #(.InW(W + 2), .Drop(G), .OutW(W), .Signed(1'b1)) u_q_sim (
      .x_i(st_im_u), .y_o(st_im), .sat_o(s_sim)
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
        first_o   <= first_in;
        y_re_o    <= second ? y_re : zero ? '0 : rd[2*W-1:W];
        y_im_o    <= second ? y_im : zero ? '0 : rd[W-1:0];
        sat_cnt_o <= (valid_i & second) ? sat_now : 3'd0;
      end
    end
  end
endmodule
