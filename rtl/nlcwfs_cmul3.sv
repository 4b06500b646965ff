// Exact complex product p = a * b (or a * conj(b)) with three real multipliers
// (Gauss / Karatsuba), pipelined: the C model's fx::cmul3
// (fixedpoint/complex.hpp), which gives the same exact numbers as the
// fx::cmul4 that hls/fft.hpp and the transfer multiply of hls/pass.hpp write
// (docs/numerics.md, "complex": both are exact, only the result formats
// differ, so one rounding of either gives the same bits).
//
//   k1 = b_re (a_re + a_im)
//   k2 = a_re (b'_im - b_re)         b' = b, or conj(b) when ConjB
//   k3 = a_im (b_re + b'_im)
//   p_re = k1 - k3,  p_im = k1 + k2
//
// so with ConjB the coefficient pre-sums are b_re - b_im and -b_im - b_re
// (p = a conj(b), the DIT twiddle of hls/fft.hpp, with no separate negation).
//
// Widths. a: AW bits, b: BW bits, both raw two's complement; the binary
// points are the caller's business (the product's fraction bits are the sum
// of the operands'). The data pre-sum a_re + a_im takes AW + 1 bits. The
// coefficient pre-sums are truncated to BW bits: the coefficients are
// fixed<CoefW, 2> of magnitude |b| <= 1 (twiddles; transfer factors, which
// are unit phase factors or 0; each part rounded by at most half an LSB,
// hls/params.hpp "Coef"), so |b_re +- b_im| <= sqrt(2) |b| < 2 fits the
// format's range [-2, 2); an assertion checks it on every cycle. (Parts
// bounded by 1 alone are not enough: b = (-1, 1) has b_im - b_re = 2.) Every
// product is at most (AW + 1) x BW bits: 20 x 18 for the 19-bit DIF
// difference (DataW = 18), one DSP48E2 each (27 x 18 signed) as long as
// AW <= 26 and BW <= 18. Products: k1 AW + BW + 1 bits, k2 and k3 AW + BW;
// the sums AW + BW + 2 bits hold every value exactly (fx::Cmul3Part's width).
//
// Pipeline, exactly Latency clock edges from the inputs to p_*_o
// (hls/params.hpp kMulLatency = 3 is the minimum):
//   1. operands and pre-sums registered
//   2. the three products registered (the DSP48E2 M register)
//   3. the two final sums registered
//   then Latency - 3 plain delay registers.
// A valid bit travels alongside (valid_i -> valid_o, Latency registers with
// the asynchronous reset), like the C model's LatencyLine: the pipeline
// advances every clock, valid or not, and the pre-sum assertion only looks
// at valid operands. The data registers have no reset: DSP48E2 pipeline
// registers only have a synchronous one, and an asynchronous reset would
// keep them in the fabric.
module nlcwfs_cmul3 #(
  parameter int unsigned AW      = 20,
  parameter int unsigned BW      = 18,
  parameter int unsigned Latency = 3,
  parameter bit          ConjB   = 1'b0
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  input  logic            valid_i,
  input  logic [AW-1:0]   a_re_i,
  input  logic [AW-1:0]   a_im_i,
  input  logic [BW-1:0]   b_re_i,
  input  logic [BW-1:0]   b_im_i,
  output logic            valid_o,
  output logic [AW+BW+1:0] p_re_o,
  output logic [AW+BW+1:0] p_im_o
);
  localparam int unsigned PW = AW + BW + 2;

  // ---- valid, Latency registers ----
  logic [Latency-1:0] valid_q;
  nlcwfs_valid_pipe #(.Depth(Latency)) u_valid (
    .clk_i(clk_i), .rst_ni(rst_ni), .valid_i(valid_i), .valid_o(valid_q)
  );
  assign valid_o = valid_q[Latency-1];

  // ---- stage 1: operands and pre-sums ----
  // Coefficient pre-sums in BW + 1 bits (exact), then checked to fit BW.
  logic signed [BW:0] bp_full, bm_full;  // b_re + b'_im, b'_im - b_re
  logic signed [BW:0] bre_x, bim_x;
  assign bre_x = $signed({b_re_i[BW-1], b_re_i});
  assign bim_x = $signed({b_im_i[BW-1], b_im_i});
  if (ConjB) begin : g_conj
    assign bp_full = bre_x - bim_x;
    assign bm_full = -bim_x - bre_x;
  end else begin : g_plain
    assign bp_full = bre_x + bim_x;
    assign bm_full = bim_x - bre_x;
  end

  logic signed [AW:0] asum;
  assign asum = $signed({a_re_i[AW-1], a_re_i}) + $signed({a_im_i[AW-1], a_im_i});

  logic signed [AW-1:0] are_q, aim_q;
  logic signed [AW:0]   asum_q;
  logic signed [BW-1:0] bre_q, bp_q, bm_q;
  always_ff @(posedge clk_i) begin
    are_q  <= $signed(a_re_i);
    aim_q  <= $signed(a_im_i);
    asum_q <= asum;
    bre_q  <= $signed(b_re_i);
    bp_q   <= bp_full[BW-1:0];
    bm_q   <= bm_full[BW-1:0];
  end

`ifndef SYNTHESIS
  // Assertions only once out of reset (inputs may be anything during it).
  logic alive_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) alive_q <= 1'b0;
    else alive_q <= 1'b1;
  end
  // The truncation of the coefficient pre-sums is exact (see the header).
  always_ff @(posedge clk_i) begin
    assert (!alive_q || !valid_i || (bp_full[BW] == bp_full[BW-1] && bm_full[BW] == bm_full[BW-1]))
    else $error("nlcwfs_cmul3: coefficient pre-sum out of %0d bits (|b_re +- b_im| >= 2): b = (%0d, %0d)",
                BW, $signed(b_re_i), $signed(b_im_i));
  end
`endif

  // ---- stage 2: products ----
  // Operands sign-extended to the product width, so that the multiplication
  // is signed and lint-clean; synthesis reduces it to the (AW+1) x BW core.
  localparam int unsigned K1W = AW + BW + 1;
  localparam int unsigned K2W = AW + BW;
  logic signed [K1W-1:0] k1_d, k1_q;
  logic signed [K2W-1:0] k2_d, k3_d, k2_q, k3_q;
  assign k1_d = $signed({{(K1W - BW){bre_q[BW-1]}}, bre_q}) * $signed({{(K1W - AW - 1){asum_q[AW]}}, asum_q});
  assign k2_d = $signed({{(K2W - AW){are_q[AW-1]}}, are_q}) * $signed({{(K2W - BW){bm_q[BW-1]}}, bm_q});
  assign k3_d = $signed({{(K2W - AW){aim_q[AW-1]}}, aim_q}) * $signed({{(K2W - BW){bp_q[BW-1]}}, bp_q});
  always_ff @(posedge clk_i) begin
    k1_q <= k1_d;
    k2_q <= k2_d;
    k3_q <= k3_d;
  end

  // ---- stage 3: final sums (exact in PW bits) ----
  logic signed [PW-1:0] k1_x, k2_x, k3_x, re_q, im_q;
  assign k1_x = $signed({k1_q[K1W-1], k1_q});
  assign k2_x = $signed({{2{k2_q[K2W-1]}}, k2_q});
  assign k3_x = $signed({{2{k3_q[K2W-1]}}, k3_q});
  always_ff @(posedge clk_i) begin
    re_q <= k1_x - k3_x;
    im_q <= k1_x + k2_x;
  end

  // ---- stages 4 .. Latency: delay ----
  if (Latency < 3) begin : g_bad_latency
    // Elaboration-time check: the three registers above are the minimum.
    $error("nlcwfs_cmul3: Latency = %0d, must be >= 3", Latency);
  end else if (Latency == 3) begin : g_out
    assign p_re_o = $unsigned(re_q);
    assign p_im_o = $unsigned(im_q);
  end else begin : g_delay
    logic [2*PW-1:0] dly_q [Latency-3];
    always_ff @(posedge clk_i) begin
      dly_q[0] <= {$unsigned(re_q), $unsigned(im_q)};
      for (int unsigned i = 1; i < Latency - 3; i++) dly_q[i] <= dly_q[i-1];
    end
    assign p_re_o = dly_q[Latency-4][2*PW-1:PW];
    assign p_im_o = dly_q[Latency-4][PW-1:0];
  end
endmodule
