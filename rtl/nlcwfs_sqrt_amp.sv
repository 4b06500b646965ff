// The load's streaming amplitude square root: one detector word per clock in,
// one stored amplitude per clock out,
//     amp_o = fx::fixed_sqrt_gain<Amp, SqrtGuard>(from_raw<Intensity>(word_i), gain_i)
// bit for bit (fixedpoint/sqrt.hpp; the call is in hls/reconstruct.hpp), with
// its saturation event. docs/architecture.md ("Detector input") and
// docs/numerics.md ("Square root") describe the unit.
//
// Formats (hls/params.hpp): word_i is Intensity = ufixed<16, -2>, the word
// times 2^-18; amp_o is Amp = ufixed<AmpW, 0>; gain_i is Gain =
// ufixed<GainW, 0> (the constant 1/K_n word, fx::cordic_inv_gain_word).
//
// Widths, as fixed_sqrt_gain derives them:
//   F        = AmpW + SqrtGuard + 1 root fraction bits (the root is taken one
//              bit below the kept guard bits, then rounded half up)
//   R        = word * 2^(2 F - 18) = word * 4^(RootBits - 8), the integer
//              radicand: 2 RootBits bits, the word in its top 8 bit pairs
//   RootBits = AmpW + SqrtGuard (19 by default): floor(sqrt(R)) =
//              floor(sqrt(word 2^-18) 2^F), one registered stage per bit;
//              stages 1..8 bring down the word's bit pairs, the rest zeros
//   root     = (floor root + 1) >> 1: the root to AmpW + SqrtGuard fraction
//              bits, half up (fixed_sqrt_gain ignores the remainder); at most
//              2^(RootBits-1), so RootBits bits unsigned
//   product  root * gain, exact: RootBits + GainW bits (37), fraction
//              AmpW + SqrtGuard + GainW; the output conversion drops
//              SqrtGuard + GainW bits with AP_RND_CONV and clamps to AmpW
//              bits with AP_SAT (nlcwfs_round_sat)
//
// The multiply, one DSP48E2 (27 x 18 signed): the root zero-extended
// (RootBits + 1 = 20 bits) on the 27-bit port. An unsigned GainW = 18-bit
// gain does not fit the 18-bit signed port, so it is split:
//     root * gain = root * gain[GainW-2:0] + (gain[GainW-1] ? root << (GainW-1) : 0)
// the first a 20 x 18 signed product (its MSB operand bit 0), the second a
// shifted copy of the root added by the DSP's post-adder (C port).
//
// Pipeline, Latency = RootBits + MulLatency + 1 (23) clocks from valid_i to
// valid_o, one word per clock, no stalls:
//   stages 1..RootBits   non-restoring steps (nlcwfs_sqrt_step)
//   MulLatency = 3 regs  A/B/C (root rounded half up, gain split) -> M -> P;
//                        MulLatency > 3 adds plain delay registers after P
//   1 reg                the rounding / saturating conversion into amp_o
// The datapath registers have no reset (DSP and SRL friendly); the valid
// pipeline and sat_o do. sat_o is 1 in the cycle of a valid output whose
// conversion saturated (one event of fixedpoint/saturation.hpp).
module nlcwfs_sqrt_amp #(
  parameter int unsigned AmpW       = 17,
  parameter int unsigned SqrtGuard  = 2,
  parameter int unsigned GainW      = 18,
  parameter int unsigned MulLatency = 3
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  input  logic [15:0]      word_i,
  input  logic [GainW-1:0] gain_i,
  output logic             valid_o,
  output logic [AmpW-1:0]  amp_o,
  output logic             sat_o
);
  localparam int unsigned WordW    = 16;                  // Intensity word
  localparam int unsigned NPairs   = WordW / 2;           // stages that bring down word bits
  localparam int unsigned RootBits = AmpW + SqrtGuard;    // 19: one stage per root bit
  localparam int unsigned RemMaxW  = RootBits + 2;        // remainder after stage RootBits - 1
  localparam int unsigned ProdW    = RootBits + GainW;    // 37: the exact product
  localparam int unsigned Drop     = SqrtGuard + GainW;   // 20: product fraction - AmpW
  localparam int unsigned Latency  = RootBits + MulLatency + 1;

  if (RootBits < NPairs) begin : g_bad_width
    $error("nlcwfs_sqrt_amp: AmpW + SqrtGuard must be >= 8 (the radicand is word << 2 (AmpW + SqrtGuard - 8))");
  end
  if (MulLatency < 3) begin : g_bad_latency
    $error("nlcwfs_sqrt_amp: MulLatency must be >= 3 (A/B, M and P registers of the DSP)");
  end

  // ------------------------------------------------------------ valid ----
  logic [Latency-1:0] valid_q;  // valid_q[k]: the word that came in k + 1 clocks ago
  nlcwfs_valid_pipe #(.Depth(Latency)) u_valid (
    .clk_i(clk_i), .rst_ni(rst_ni), .valid_i(valid_i), .valid_o(valid_q)
  );

  // --------------------------------------------------- root, 1 bit/stage ----
  // Stage j (1..RootBits) registers root_q[j] (j bits, zero-extended) and,
  // except the last, rem_q[j] (j + 3 bits, sign-extended). word_q[j] is the
  // word shifted left 2 j: its top pair is the one stage j + 1 brings down.
  logic [RootBits-1:0] root_q [1:RootBits];
  logic [RemMaxW-1:0]  rem_q  [1:RootBits-1];
  logic [WordW-1:0]    word_q [1:NPairs-1];

  for (genvar j = 1; j <= RootBits; j++) begin : g_stage
    logic [1:0] pair;
    if (j == 1) begin : g_pair_in
      assign pair = word_i[WordW-1:WordW-2];
    end else if (j <= NPairs) begin : g_pair_word
      assign pair = word_q[j-1][WordW-1:WordW-2];
    end else begin : g_pair_zero
      assign pair = 2'b00;
    end

    if (j < NPairs) begin : g_word
      always_ff @(posedge clk_i) begin
        if (j == 1) begin
          word_q[j] <= {word_i[WordW-3:0], 2'b00};
        end else begin
          word_q[j] <= {word_q[j-1][WordW-3:0], 2'b00};
        end
      end
    end

    logic [j+2:0]   rem;   // j + 3 bits
    logic [j-1:0]   root;  // j bits
    if (j == 1) begin : g_first
      // Remainder 0 and no root bits yet: rem = pair - 1, bit = (rem >= 0).
      assign rem  = {2'b00, pair} - 4'd1;
      assign root = ~rem[3];
    end else begin : g_step
      nlcwfs_sqrt_step #(
        .RootW(j - 1)
      ) u_step (
        .rem_i (rem_q[j-1][j+1:0]),
        .root_i(root_q[j-1][j-2:0]),
        .bits_i(pair),
        .rem_o (rem),
        .root_o(root)
      );
    end

    always_ff @(posedge clk_i) begin
      root_q[j] <= RootBits'(root);
    end
    if (j < RootBits) begin : g_rem
      always_ff @(posedge clk_i) begin
        rem_q[j] <= RemMaxW'($signed(rem));
      end
    end else begin : g_rem_last
      // The last remainder only decides the last root bit (its sign, inside
      // the step); fixed_sqrt_gain does not use it otherwise.
      logic unused_rem;
      assign unused_rem = ^rem;
    end
  end

  // ------------------------------------------------- gain multiply (DSP) ----
  logic [RootBits-1:0] root2, root_r;
  assign root2  = root_q[RootBits];
  // Half up to AmpW + SqrtGuard fraction bits: (root2 + 1) >> 1.
  assign root_r = {1'b0, root2[RootBits-1:1]} + RootBits'(root2[0]);

  logic [RootBits:0]    a_q;   // root, zero-extended: 20-bit signed A operand
  logic [GainW-1:0]     b_q;   // gain without its MSB: 18-bit signed B operand, >= 0
  logic [ProdW-1:0]     c_q, c2_q;  // gain MSB term: root << (GainW - 1), or 0
  logic [ProdW:0]       m_q;   // a * b, signed, >= 0
  logic [ProdW:0]       p_q;   // root * gain, >= 0 (its top bit is 0)
  always_ff @(posedge clk_i) begin
    a_q  <= {1'b0, root_r};
    b_q  <= {1'b0, gain_i[GainW-2:0]};
    c_q  <= gain_i[GainW-1] ? (ProdW'(root_r) << (GainW - 1)) : '0;
    m_q  <= ($signed(a_q) * $signed(b_q));
    c2_q <= c_q;
    p_q  <= $signed(m_q) + $signed({1'b0, c2_q});
  end

  logic [ProdW:0] prod;  // the product after MulLatency registers
  if (MulLatency == 3) begin : g_no_extra
    assign prod = p_q;
  end else begin : g_extra
    logic [ProdW:0] pd_q [MulLatency-3];
    always_ff @(posedge clk_i) begin
      pd_q[0] <= p_q;
      for (int k = 1; k < MulLatency - 3; k++) pd_q[k] <= pd_q[k-1];
    end
    assign prod = pd_q[MulLatency-4];
  end

  // ------------------------------------------------ output conversion ----
  logic [AmpW-1:0] amp;
  logic            sat;
  nlcwfs_round_sat #(
    .InW   (ProdW + 1),
    .Drop  (Drop),
    .OutW  (AmpW),
    .Signed(1'b0)
  ) u_round (
    .x_i  (prod),
    .y_o  (amp),
    .sat_o(sat)
  );

  logic [AmpW-1:0] amp_q;
  logic            sat_q;
  always_ff @(posedge clk_i) begin
    amp_q <= amp;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sat_q <= 1'b0;
    end else begin
      sat_q <= sat & valid_q[Latency-2];
    end
  end

  assign valid_o = valid_q[Latency-1];
  assign amp_o   = amp_q;
  assign sat_o   = sat_q;
endmodule
