// The rounding of one complex sample: nlcwfs_round_sat on the real and on
// the imaginary part (AP_RND_CONV, AP_SAT; docs/numerics.md sections 2, 3),
// and the number of saturation events of the sample, as the C model's
// quantise_complex counts them (fixedpoint/quantise.hpp: one event a part).
// The datapath units that round a complex value use it: the transfer
// multiply (rtl/nlcwfs_transfer_mul.sv) and the tail's rotation
// (rtl/nlcwfs_tail.sv).
//
//   x_re_i, x_im_i  InW-bit raw words (two's complement when Signed), the
//                   exact value with Drop bits below the output LSB
//   y_re_o, y_im_o  the rounded, clamped OutW-bit parts
//   sat_cnt_o       0 .. 2: how many of the two parts saturated (2 bits)
// Combinational, like nlcwfs_round_sat.
module nlcwfs_round_sat_c #(
  parameter int unsigned InW    = 20,
  parameter int unsigned Drop   = 2,
  parameter int unsigned OutW   = 18,
  parameter bit          Signed = 1'b1
) (
  input  logic [InW-1:0]  x_re_i,
  input  logic [InW-1:0]  x_im_i,
  output logic [OutW-1:0] y_re_o,
  output logic [OutW-1:0] y_im_o,
  output logic [1:0]      sat_cnt_o
);
  logic sat_re, sat_im;
  nlcwfs_round_sat #(.InW(InW), .Drop(Drop), .OutW(OutW), .Signed(Signed)) u_re (
    .x_i(x_re_i), .y_o(y_re_o), .sat_o(sat_re)
  );
  nlcwfs_round_sat #(.InW(InW), .Drop(Drop), .OutW(OutW), .Signed(Signed)) u_im (
    .x_i(x_im_i), .y_o(y_im_o), .sat_o(sat_im)
  );
  assign sat_cnt_o = {1'b0, sat_re} + {1'b0, sat_im};
endmodule
