// The N x N frame buffer of complex samples ({im, re}, DataW bits each),
// split into Lanes banks so that Lanes row (or column) engines can read and
// write Lanes samples per cycle without conflicts: element (r, c) in bank
// (r + c) mod Lanes at address r * (N / Lanes) + c / Lanes, the map of every
// banked memory of the loop (rtl/nlcwfs_banked_ram.sv derives it;
// docs/architecture.md, "Lanes").
//
// Read: lanes present (row, col) with re_i in cycle t; data in cycle t + 1.
// Write: lanes present (row, col, data) with we_i. All lanes of a port act
// together (one enable per port): the engines move in lock step.
module nlcwfs_frame_buffer #(
  parameter int unsigned Log2N = 7,
  parameter int unsigned DataW = 18,
  parameter int unsigned Lanes = 1
) (
  input  logic                          clk_i,
  input  logic                       re_i,
  input  logic [Lanes*Log2N-1:0]     rrow_i,   // lane i at [i*Log2N +: Log2N]
  input  logic [Lanes*Log2N-1:0]     rcol_i,
  output logic [Lanes*2*DataW-1:0]   rdata_o,  // lane i at [i*2*DataW +: 2*DataW]
  input  logic                       we_i,
  input  logic [Lanes*Log2N-1:0]     wrow_i,
  input  logic [Lanes*Log2N-1:0]     wcol_i,
  input  logic [Lanes*2*DataW-1:0]   wdata_i
);
  nlcwfs_banked_ram #(
    .Log2N (Log2N),
    .Width (2 * DataW),
    .Lanes (Lanes),
    .Planes(1)
  ) u_banks (
    .clk_i   (clk_i),
    .re_i    (re_i),
    .rplane_i(1'b0),
    .rrow_i  (rrow_i),
    .rcol_i  (rcol_i),
    .rdata_o (rdata_o),
    .we_i    ({Lanes{we_i}}),
    .wplane_i(1'b0),
    .wrow_i  (wrow_i),
    .wcol_i  (wcol_i),
    .wdata_i (wdata_i)
  );
endmodule
