// The tilt start's slopes, once per frame after the start amplitude
// (hls/tilt.hpp tilt_slope; docs/architecture.md section 4, "The tilt
// start"): for plane p = 0 .. P - 1 and axis x then y, the centroid
// c = sign(m) floor(|m| 2^F / s) of the window moment m (X_p or Y_p) over
// the window sum s = S_p (0 when s = 0), then g_axis += round(c w_p 2^-24),
// 32 bits, modulo one turn per pixel. No multiplier: the quotient comes MSB
// first, one restoring step a cycle, and its product with w_p is built
// alongside by Horner (acc = 2 acc + bit w_p), the exact c w_p.
//
// Timing: start_i in cycle t -> done_o (one-cycle pulse) in cycle
// t + 2 P (Q + 2) = 2 P hls::Params::kTiltStepClocks, Q = Log2N + F quotient
// bits: each (plane, axis) step takes its operands (1 cycle; the first in
// cycle t itself), runs Q division steps and adds its term (1 cycle). gx_o,
// gy_o are valid with done_o and held until the next start_i.
module nlcwfs_tilt_slope #(
  parameter int unsigned Log2N     = 7,
  parameter int unsigned MaxPlanes = 8,
  parameter int unsigned SumW      = 36,  // S_p, unsigned
  parameter int unsigned MomW      = 45,  // X_p, Y_p, signed
  parameter int unsigned WeightW   = 39   // w_p, signed, |w| < 2^38, 40 fraction bits
) (
  input  logic                              clk_i,
  input  logic                              rst_ni,
  input  logic                              start_i,
  input  logic [$clog2(MaxPlanes+1)-1:0]    planes_i,
  // the load's moment sums of plane plane_o (rtl/nlcwfs_load.sv), combinational
  output logic [$clog2(MaxPlanes)-1:0]      plane_o,
  input  logic [SumW-1:0]                   s_i,
  input  logic [MomW-1:0]                   x_i,
  input  logic [MomW-1:0]                   y_i,
  input  logic [MaxPlanes*WeightW-1:0]      w_i,
  output logic                              done_o,
  output logic [31:0]                       gx_o,
  output logic [31:0]                       gy_o
);
  localparam int unsigned F     = 16;            // hls::Params::kTiltCentroidFrac
  localparam int unsigned Q     = Log2N + F;     // kTiltQuotientBits
  localparam int unsigned DivW  = MomW + F;      // |m| 2^F
  localparam int unsigned AccW  = Q + WeightW;   // |c| w: below 2^(Q + WeightW - 1)
  localparam int unsigned Shift = F + 40 - 32;   // the term's dropped bits (24)
  localparam int unsigned JW    = $clog2(2 * MaxPlanes);
  localparam int unsigned KW    = $clog2(Q + 2);
  localparam int unsigned IW    = $clog2(DivW);

  logic          busy_q, done_q;
  logic [JW-1:0] j_q;      // step: plane j / 2, axis j % 2 (0: x)
  logic [KW-1:0] k_q;      // 0: take, 1 .. Q: division steps, Q + 1: add
  logic [DivW-1:0] div_q;  // |m| 2^F
  logic [SumW:0]   rem_q;  // the partial remainder: < 2 s
  logic            neg_q;
  logic signed [AccW:0] acc_q;  // the quotient so far times w, signed with w
  logic [31:0]     gx_q, gy_q;

  // Take: the next step's operands, plane j / 2 and axis j % 2 (step 0 in
  // the cycle of start_i), read from the load and latched.
  logic [JW-1:0]          j_take;
  logic signed [MomW-1:0] m_take;
  logic [MomW-1:0]        mag_take;
  logic [DivW-1:0]        div_take;
  assign j_take   = start_i ? '0 : j_q + 1'b1;
  assign plane_o  = j_take[JW-1:1];
  assign m_take   = j_take[0] ? y_i : x_i;
  assign mag_take = m_take[MomW-1] ? MomW'(-m_take) : MomW'(m_take);
  assign div_take = {mag_take, {F{1'b0}}};
  logic [SumW-1:0]           s_q;
  logic signed [WeightW-1:0] w_q;

  // One restoring step: bring down dividend bit Q - k.
  logic [SumW-1:0]  s_cur;
  logic [SumW+1:0]  trial;
  logic             bit_take;
  logic [IW-1:0]    b_idx;
  assign s_cur    = s_q;
  assign b_idx    = IW'(Q) - IW'(k_q);
  assign trial    = {rem_q, div_q[b_idx]};
  assign bit_take = trial >= {2'b0, s_cur};

  // The add: round(c w 2^-Shift), c = +-quotient (0 for a dark plane).
  logic signed [AccW:0] prod;
  logic [31:0]          term;
  assign prod = s_cur == '0 ? '0 : (neg_q ? -acc_q : acc_q);
  assign term = 32'((prod >>> Shift) + (AccW + 1)'(prod[Shift-1]));

  logic last_step;
  assign last_step = j_q == JW'(2 * planes_i - 1);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      done_q <= 1'b0;
      j_q    <= '0;
      k_q    <= '0;
      div_q  <= '0;
      rem_q  <= '0;
      neg_q  <= 1'b0;
      s_q    <= '0;
      w_q    <= '0;
      acc_q  <= '0;
      gx_q   <= '0;
      gy_q   <= '0;
    end else begin
      done_q <= 1'b0;
      if (start_i || (busy_q && k_q == '0)) begin
        // take (start_i: step 0 at once)
        busy_q <= 1'b1;
        j_q    <= j_take;
        k_q    <= KW'(1);
        div_q  <= div_take;
        rem_q  <= (SumW + 1)'(div_take >> Q);
        neg_q  <= m_take[MomW-1];
        s_q    <= s_i;
        w_q    <= w_i[32'(plane_o)*WeightW+:WeightW];
        acc_q  <= '0;
        if (start_i) begin
          gx_q <= '0;
          gy_q <= '0;
        end
      end else if (busy_q && k_q <= KW'(Q)) begin
        rem_q <= bit_take ? (SumW + 1)'(trial - {2'b0, s_cur}) : trial[SumW:0];
        acc_q <= (acc_q <<< 1) + (bit_take ? (AccW + 1)'(w_q) : '0);
        k_q   <= k_q + 1'b1;
      end else if (busy_q) begin
        // k = Q + 1: the add
        if (j_q[0]) gy_q <= gy_q + term;
        else gx_q <= gx_q + term;
        if (last_step) begin
          busy_q <= 1'b0;
          done_q <= 1'b1;
        end else begin
          k_q <= '0;
        end
      end
    end
  end
  assign done_o = done_q;
  assign gx_o   = gx_q;
  assign gy_o   = gy_q;
endmodule
