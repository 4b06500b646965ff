// A valid bit delayed by 1 .. Depth clocks: valid_o[k] is valid_i of k + 1
// clock edges ago, so valid_o[Depth-1] travels with a Depth-register
// datapath. The valid pipelines of the multiplier (rtl/nlcwfs_cmul3.sv: the
// C model's LatencyLine, hls/pass.hpp), the load's square root
// (rtl/nlcwfs_sqrt_amp.sv) and the tail (rtl/nlcwfs_tail.sv, which also
// reads the intermediate taps). Asynchronous active-low reset to all zero:
// unlike the data beside it, a valid bit must be defined after reset.
// Depth >= 2.
module nlcwfs_valid_pipe #(
  parameter int unsigned Depth = 3
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  output logic [Depth-1:0] valid_o
);
  if (Depth < 2) begin : g_bad_depth
    $error("nlcwfs_valid_pipe: Depth = %0d, must be >= 2", Depth);
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) valid_o <= '0;
    else valid_o <= {valid_o[Depth-2:0], valid_i};
  end
endmodule
