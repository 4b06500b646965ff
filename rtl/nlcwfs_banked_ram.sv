// A memory of Planes x N x N words of Width bits, split into Lanes banks so
// that Lanes engines read and write Lanes words per cycle without conflicts
// (docs/architecture.md, "Lanes"; hls/banks.hpp is the C model's map):
//   element (plane, r, c) lives in bank (r + c) mod Lanes, at address
//   {plane, r, c / Lanes} within the bank.
// Lanes consecutive rows at one column, and Lanes consecutive columns at one
// row, fall in Lanes different banks; lane i's bank is then (base + i) mod
// Lanes with base = (r_0 + c_0) mod Lanes, so the lane-to-bank crossbar is a
// rotation by base, and the read data come back through the inverse rotation
// one cycle later (the banks' read latency). The address within the bank is
// unique: for a fixed r, the columns of one bank are one per group of Lanes
// consecutive columns. Lanes = 1 is one RAM at {plane, r, c} and no crossbar.
//
// Read: lanes present (row, col) with re_i in cycle t; data in cycle t + 1
// (one enable for all lanes: a lane that did not ask ignores its word).
// Write: lane i presents (row, col, data) with we_i[i]: the tail writes the
// phase of pupil pixels only. One plane per port: the engines move in lock
// step.
module nlcwfs_banked_ram #(
  parameter int unsigned Log2N  = 7,
  parameter int unsigned Width  = 36,
  parameter int unsigned Lanes  = 1,
  parameter int unsigned Planes = 1   // a power of two
) (
  input  logic                       clk_i,
  input  logic                       re_i,
  input  logic [$clog2(Planes > 1 ? Planes : 2)-1:0] rplane_i,  // 1 bit, unused, at Planes = 1
  input  logic [Lanes*Log2N-1:0]     rrow_i,   // lane i at [i*Log2N +: Log2N]
  input  logic [Lanes*Log2N-1:0]     rcol_i,
  output logic [Lanes*Width-1:0]     rdata_o,  // lane i at [i*Width +: Width]
  input  logic [Lanes-1:0]           we_i,     // lane i at [i]
  input  logic [$clog2(Planes > 1 ? Planes : 2)-1:0] wplane_i,
  input  logic [Lanes*Log2N-1:0]     wrow_i,
  input  logic [Lanes*Log2N-1:0]     wcol_i,
  input  logic [Lanes*Width-1:0]     wdata_i
);
  // (Lanes are packed into flat vectors: yosys 0.23 reads no multi-dimensional
  // packed ports.)
  localparam int unsigned N = 1 << Log2N;
  localparam int unsigned PlaneBits = $clog2(Planes);
  localparam int unsigned BankDepth = Planes * N * N / Lanes;
  localparam int unsigned LW = Lanes > 1 ? $clog2(Lanes) : 1;
  localparam int unsigned Log2L = $clog2(Lanes);
  localparam int unsigned BW = $clog2(BankDepth);

  if ((Lanes & (Lanes - 1)) != 0 || Lanes > N || (Planes & (Planes - 1)) != 0) begin : g_bad
    $error("nlcwfs_banked_ram: Lanes must be a power of two <= N, Planes a power of two");
  end

  // Bank of lane 0 (the rotation of the crossbar) on each port.
  logic [LW-1:0] rbase, wbase, rbase_q;
  if (Lanes > 1) begin : g_base
    assign rbase = rrow_i[LW-1:0] + rcol_i[LW-1:0];
    assign wbase = wrow_i[LW-1:0] + wcol_i[LW-1:0];
  end else begin : g_nobase
    assign rbase = '0;
    assign wbase = '0;
  end

  always_ff @(posedge clk_i) begin
    if (re_i) rbase_q <= rbase;
  end

  logic [Width-1:0] bank_rdata [Lanes];
  for (genvar b = 0; b < Lanes; b++) begin : g_bank
    // Bank b serves lane (b - base) mod Lanes.
    logic [LW-1:0]          rl, wl;
    logic [Log2N-1:0]       rr, wr;
    logic [Log2N-Log2L-1:0] rc_hi, wc_hi;  // column / Lanes
    logic [BW-1:0]          raddr, waddr;
    assign rl    = LW'(b) - rbase;
    assign wl    = LW'(b) - wbase;
    assign rr    = rrow_i[32'(rl)*Log2N+:Log2N];
    assign rc_hi = rcol_i[32'(rl)*Log2N+Log2L+:Log2N-Log2L];
    assign wr    = wrow_i[32'(wl)*Log2N+:Log2N];
    assign wc_hi = wcol_i[32'(wl)*Log2N+Log2L+:Log2N-Log2L];
    if (Planes > 1) begin : g_planes
      assign raddr = {rplane_i[PlaneBits-1:0], rr, rc_hi};
      assign waddr = {wplane_i[PlaneBits-1:0], wr, wc_hi};
    end else begin : g_one_plane
      assign raddr = {rr, rc_hi};
      assign waddr = {wr, wc_hi};
      // One plane: the plane inputs are 1 bit wide and select nothing.
      logic unused_plane;
      assign unused_plane = rplane_i[0] ^ wplane_i[0];
    end
    nlcwfs_sdp_ram #(
      .Width(Width),
      .Depth(BankDepth)
    ) u_ram (
      .clk_i  (clk_i),
      .we_i   (we_i[wl]),
      .waddr_i(waddr),
      .wdata_i(wdata_i[32'(wl)*Width+:Width]),
      .re_i   (re_i),
      .raddr_i(raddr),
      .rdata_o(bank_rdata[b])
    );
  end

  // Lane i's data come from bank (base + i) mod Lanes, one cycle later.
  for (genvar i = 0; i < Lanes; i++) begin : g_lane
    logic [LW-1:0] bank_of_lane;
    assign bank_of_lane = rbase_q + LW'(i);
    assign rdata_o[i*Width+:Width] = bank_rdata[bank_of_lane];
  end

`ifndef SYNTHESIS
  // The access pattern the banking relies on: every lane in its own bank.
  for (genvar i = 1; i < Lanes; i++) begin : g_check
    logic [LW-1:0] rs, ws;
    assign rs = rrow_i[i*Log2N+:LW] + rcol_i[i*Log2N+:LW];
    assign ws = wrow_i[i*Log2N+:LW] + wcol_i[i*Log2N+:LW];
    always_ff @(posedge clk_i) begin
      if (re_i) assert (rs == rbase + LW'(i)) else $error("banked ram: lane %0d read outside its bank", i);
      if (we_i[i]) assert (ws == wbase + LW'(i)) else $error("banked ram: lane %0d write outside its bank", i);
    end
  end
`endif
endmodule
