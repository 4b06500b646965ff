// The unload of a frame (hls/reconstruct.hpp detail::unload_phase): the N^2
// previous-phase words, the last loop's pupil angles in 16-bit turns (0
// outside the pupil), row-major to an AXI4-Stream master, Lanes words per
// beat (word k in tdata bits [16k +: 16], consecutive columns of one row:
// Lanes distinct banks of the phase memory, rtl/nlcwfs_banked_ram.sv), TLAST
// on the last beat. The phase memory's read register is the output register:
// a read is issued when the register is empty or its beat is taken in this
// cycle, and the register holds its beat while TREADY is low, so backpressure
// needs no skid buffer. Without stalls: N^2 / Lanes + 1 cycles (one read
// clock, then a beat per clock), hls/cycles.hpp unload.
module nlcwfs_unload #(
  parameter int unsigned Log2N  = 7,
  parameter int unsigned AngleW = 16,
  parameter int unsigned Lanes  = 1
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,
  input  logic                         active_i,  // the frame control is in its unload state
  // phase memory read port, lane k at (row, column k)
  output logic                         re_o,
  output logic [Lanes*Log2N-1:0]       rrow_o,
  output logic [Lanes*Log2N-1:0]       rcol_o,
  input  logic [Lanes*AngleW-1:0]      rdata_i,
  // AXI4-Stream master
  output logic                         m_tvalid_o,
  input  logic                         m_tready_i,
  output logic [Lanes*AngleW-1:0]      m_tdata_o,
  output logic                         m_tlast_o,
  output logic                         done_o     // the last beat is taken this cycle
);
  localparam int unsigned Log2L = $clog2(Lanes);
  localparam int unsigned PW = 2 * Log2N - Log2L;  // beats of a frame: 2^PW

  logic [PW:0] issued_q, sent_q;
  logic        take;

  assign take      = m_tvalid_o && m_tready_i;
  assign re_o      = active_i && issued_q < (PW + 1)'(1 << PW) && (!m_tvalid_o || take);
  assign m_tdata_o = rdata_i;
  assign m_tlast_o = sent_q == (PW + 1)'((1 << PW) - 1);
  assign done_o    = take && m_tlast_o;

  logic [Log2N-1:0] row_unused;
  nlcwfs_beat_pixels #(
    .Log2N(Log2N),
    .Lanes(Lanes)
  ) u_pixels (
    .beat_i(issued_q[PW-1:0]),
    .row_o (row_unused),
    .rows_o(rrow_o),
    .cols_o(rcol_o)
  );

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      issued_q   <= '0;
      sent_q     <= '0;
      m_tvalid_o <= 1'b0;
    end else if (!active_i) begin
      issued_q   <= '0;
      sent_q     <= '0;
      m_tvalid_o <= 1'b0;
    end else begin
      if (re_o) issued_q <= issued_q + 1'b1;
      if (take) sent_q <= sent_q + 1'b1;
      if (re_o) m_tvalid_o <= 1'b1;
      else if (take) m_tvalid_o <= 1'b0;
    end
  end
endmodule
