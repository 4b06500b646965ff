// The pixels of one beat of a row-major plane with Lanes words a beat
// (docs/architecture.md, "Lanes"): beat b is row b / (N / Lanes), and word k
// is at column (b mod (N / Lanes)) Lanes + k, so a beat is Lanes consecutive
// columns of one row, Lanes distinct banks (rtl/nlcwfs_banked_ram.sv). One
// address map for the load (its amplitude and phase writes) and the unload
// (its phase reads); combinational.
module nlcwfs_beat_pixels #(
  parameter int unsigned Log2N = 7,
  parameter int unsigned Lanes = 1
) (
  input  logic [2*Log2N-$clog2(Lanes)-1:0] beat_i,
  output logic [Log2N-1:0]                 row_o,   // the beat's row (every word's)
  output logic [Lanes*Log2N-1:0]           rows_o,  // word k's row in bits [k Log2N +: Log2N]
  output logic [Lanes*Log2N-1:0]           cols_o   // word k's column, likewise
);
  localparam int unsigned Log2L = $clog2(Lanes);
  localparam int unsigned GW = 2 * Log2N - Log2L;

  logic [Log2N-1:0] x0;  // the column of word 0
  assign row_o = beat_i[GW-1-:Log2N];
  assign x0    = Log2N'(32'(beat_i[GW-Log2N-1:0]) << Log2L);
  for (genvar k = 0; k < Lanes; k++) begin : g_word
    assign rows_o[k*Log2N+:Log2N] = row_o;
    assign cols_o[k*Log2N+:Log2N] = x0 + Log2N'(k);
  end
endmodule
