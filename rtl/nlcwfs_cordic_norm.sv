// The front of CORDIC vectoring, two registered stages (fixedpoint/cordic.hpp
// cordic_vector, fixedpoint/lzc.hpp normalise_shift; docs/numerics.md,
// "CORDIC"):
//   stage 1  s = min(redundant sign bits of x, y): the leading-zero count of
//            mag(x) | mag(y), mag(v) = v < 0 ? ~v : v, over the W - 1 bits
//            below the sign (W - 1 when both are 0 or -1); x, y <<= s. Exact:
//            the shift only drops copies of the sign. Afterwards
//            max(|x|, |y|) >= 2^(W-2) unless x = y = 0.
//   stage 2  x, y <<= G (guard bits) into Wv = W + G + 2 bits; (0, 0) becomes
//            (2^(W-2+G), 0), phase 0 by definition; flip = x < 0, and if so
//            x, y = -x, -y (a half turn). The negation of -2^(W-1+G) needs
//            the bit above W + G; the micro-rotations need one more
//            (fixedpoint/cordic.hpp: the length stays below 2^(W+1+G)).
// The model tests zero before shifting; a zero pair shifted stays zero, so
// stage 2 tests the shifted pair. shift_o and zero_o come with x_o: the
// relaxed amplitude (nlcwfs_tail, VariantUnits) undoes the shift on the
// vectoring magnitude. Datapath registers, no reset.
module nlcwfs_cordic_norm #(
  parameter int unsigned W = 18,
  parameter int unsigned G = 4
) (
  input  logic             clk_i,
  input  logic [W-1:0]     x_i,
  input  logic [W-1:0]     y_i,
  output logic [W+G+1:0]   x_o,
  output logic [W+G+1:0]   y_o,
  output logic             flip_o,
  output logic [$clog2(W)-1:0] shift_o,
  output logic             zero_o
);
  localparam int unsigned Wv = W + G + 2;
  localparam int unsigned SW = $clog2(W);  // shift count 0 .. W - 1

  // ------------------------------------------------ stage 1: normalise ----
  logic [W-2:0] mag;  // mag(x) | mag(y) without the sign position (always 0)
  logic [SW-1:0] s;
  assign mag = (x_i[W-2:0] ^ {(W - 1){x_i[W-1]}}) | (y_i[W-2:0] ^ {(W - 1){y_i[W-1]}});

  // Leading zeros of mag: the position of its highest set bit b gives
  // s = W - 2 - b (the last match of the loop wins).
  always_comb begin
    s = SW'(W - 1);
    for (int unsigned b = 0; b < W - 1; b++) begin
      if (mag[b]) s = SW'(W - 2 - b);
    end
  end

  logic [W-1:0] xn_q, yn_q;
  logic [SW-1:0] s_q;
  always_ff @(posedge clk_i) begin
    xn_q <= x_i << s;
    yn_q <= y_i << s;
    s_q  <= s;
  end

  // ------------------------------------------ stage 2: guard bits, flip ----
  logic          zero, flip;
  logic [Wv-1:0] xg, yg;
  assign zero = (xn_q == '0) && (yn_q == '0);
  assign xg   = zero ? Wv'(1) << (W - 2 + G) : {{2{xn_q[W-1]}}, xn_q, {G{1'b0}}};
  assign yg   = {{2{yn_q[W-1]}}, yn_q, {G{1'b0}}};
  assign flip = xn_q[W-1];  // 0 for the zero pair, as its replacement is > 0

  always_ff @(posedge clk_i) begin
    x_o    <= flip ? -xg : xg;
    y_o    <= flip ? -yg : yg;
    flip_o <= flip;
    shift_o <= s_q;
    zero_o <= zero;
  end
endmodule
