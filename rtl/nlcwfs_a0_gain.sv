// a0 / K_n for the pupil-amplitude reset (the GS variant units), once per
// frame, serial and without a DSP: hls/reconstruct.hpp start_amplitude_gain,
//     a0g = quantise<Amp>(a0 * inv_gain)
// with Amp = ufixed<AmpW, 0> and the 1/K_n word ufixed<GainW, 0>. The
// product is exact in AmpW + GainW bits (Horner, the gain word MSB first:
// acc = 2 acc + (bit ? a0 : 0)); the conversion rounds convergently and
// saturates (one event, which a0 < 1/2 and 1/K_n < 1 never cause; the flag
// is counted all the same, as the C model counts it).
//
// Timing: start_i in cycle t (a0_i valid from t to done_o) -> done_o
// (one-cycle pulse) in cycle t + GainW + 1 = hls::Params::kA0GainLatency:
// GainW cycles of partial products, t .. t + GainW - 1, then the rounding.
// a0g_o and sat_o are valid with done_o and held until the next start_i.
module nlcwfs_a0_gain #(
  parameter int unsigned AmpW  = 17,
  parameter int unsigned GainW = 18
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  input  logic            start_i,
  input  logic [AmpW-1:0] a0_i,
  input  logic [GainW-1:0] gain_i,
  output logic            done_o,
  output logic [AmpW-1:0] a0g_o,
  output logic            sat_o
);
  localparam int unsigned PW = AmpW + GainW;
  localparam int unsigned CW = $clog2(GainW + 1);

  logic          busy_q, round_q;
  logic [CW-1:0] bit_q;  // the gain bit of this cycle, GainW - 1 .. 0
  logic [PW-1:0] acc_q, acc_d;
  logic          gbit;
  assign gbit  = gain_i[bit_q];
  assign acc_d = (start_i ? '0 : {acc_q[PW-2:0], 1'b0}) + ((start_i ? gain_i[GainW-1] : gbit) ? PW'(a0_i) : '0);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q  <= 1'b0;
      round_q <= 1'b0;
      bit_q   <= '0;
      acc_q   <= '0;
    end else begin
      round_q <= 1'b0;
      if (start_i) begin
        busy_q <= GainW > 1;
        round_q <= GainW == 1;
        bit_q  <= CW'(GainW - 2);
        acc_q  <= acc_d;
      end else if (busy_q) begin
        acc_q <= acc_d;
        if (bit_q == '0) begin
          busy_q  <= 1'b0;
          round_q <= 1'b1;
        end else begin
          bit_q <= bit_q - 1'b1;
        end
      end
    end
  end

  // The rounding cycle: acc holds a0 * gain (AmpW + GainW fraction bits).
  logic [AmpW-1:0] r;
  logic            r_sat;
  nlcwfs_round_sat #(.InW(PW), .Drop(GainW), .OutW(AmpW), .Signed(1'b0)) u_round (
    .x_i(acc_q), .y_o(r), .sat_o(r_sat)
  );
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      done_o <= 1'b0;
      a0g_o  <= '0;
      sat_o  <= 1'b0;
    end else begin
      done_o <= round_q;
      if (round_q) begin
        a0g_o <= r;
        sat_o <= r_sat;
      end
    end
  end
endmodule
