// Addresses of one pass (hls/pass.hpp PassEngine::run): the reader's tokens,
// the address of the sample entering the tail, the writer's address, and the
// end of the pass.
//
//   reader   cycle 1 (start_i) .. cycle PassTokens: token t = 0 .. PassTokens - 1,
//            PassTokens = N^2 / Lanes + 2 (N - 1): the pixels, then the zero
//            flush tokens that push the SDF delay lines out (pixel_o = 0).
//            Token t of lane i is line (t >> log2 N) * Lanes + i, position
//            t & (N - 1); a row pass reads (line, pos), a column pass (pos,
//            line) (hls/pass.hpp address()).
//   tail     the address of the k-th sample entering the tail, k counted
//            from the pass start (tail_step_i: one entered this cycle).
//   writer   the address of the k-th result, k counted likewise (write_i);
//            last_o in the cycle of the pass's last write.
// All lanes move in lock step, so one counter per stream serves them.
// columns_i must hold for the whole pass.
//
// Tokens = 1 (the overlapped passes, docs/architecture.md, "Overlapped
// passes"): while run_i the reader puts a token in every cycle: a pass's
// N^2 / Lanes pixels from start_i on, then junk (rd_pixel_o low) until the
// next start_i, which the frame control gives in the cycle after
// gap_done_o (the gap_len_i-th junk token), or until the frame's last pass
// is written. columns_i is the reader's pass's, from its start_i cycle on.
// The tail and the writer count their pass's pixels modulo N^2 / Lanes
// (their words are the passes' real ones only: rtl/nlcwfs_lane.sv), from
// clear_i (the frame's, nothing in flight), and keep their own direction,
// which flips with every pass (row and column passes alternate).
module nlcwfs_pass_seq #(
  parameter int unsigned Log2N  = 7,
  parameter int unsigned Lanes  = 1,
  parameter bit          Tokens = 1'b0
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic                        start_i,    // cycle 1 of a pass
  input  logic                        columns_i,
  input  logic                        clear_i,    // Tokens: a frame's start, nothing in flight
  input  logic                        run_i,      // Tokens: the frame's passes are running
  input  logic [15:0]                 gap_len_i,  // Tokens: junk tokens before the next pass (>= 2)
  output logic                        gap_done_o, // Tokens: this cycle's token is the last of the gap
  // reader
  output logic                        rd_valid_o, // a token this cycle
  output logic                        rd_pixel_o, // ... and it is a pixel (not flush)
  output logic [Lanes*Log2N-1:0]     rd_row_o,
  output logic [Lanes*Log2N-1:0]     rd_col_o,
  // tail
  input  logic                        tail_step_i,
  output logic [Lanes*Log2N-1:0]     tail_row_o,
  output logic [Lanes*Log2N-1:0]     tail_col_o,
  // writer
  input  logic                        write_i,
  output logic [Lanes*Log2N-1:0]     wr_row_o,
  output logic [Lanes*Log2N-1:0]     wr_col_o,
  output logic                        last_o
);
  localparam int unsigned N = 1 << Log2N;
  localparam int unsigned PerLane = N * N / Lanes;  // pixels per lane
  localparam int unsigned PassTokens = PerLane + 2 * (N - 1);  // back to back: pixels and flush
  localparam int unsigned CW = $clog2(PassTokens + 1);
  localparam int unsigned KW = $clog2(PerLane);

  // ---- reader ----
  logic [CW-1:0] rd_cnt_q, rd_idx;
  assign rd_idx     = start_i ? '0 : rd_cnt_q;
  if (!Tokens) begin : g_rd_flush
    logic rd_active_q;
    // a pass's pixels and its 2 (N - 1) flush tokens, then nothing
    assign rd_valid_o = start_i | rd_active_q;
    assign rd_pixel_o = rd_valid_o && rd_idx < CW'(PerLane);
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        rd_active_q <= 1'b0;
        rd_cnt_q    <= '0;
      end else if (rd_valid_o) begin
        rd_active_q <= rd_idx + 1'b1 < CW'(PassTokens);
        rd_cnt_q    <= rd_idx + 1'b1;
      end
    end
    assign gap_done_o = 1'b0;
    logic unused_tokens;
    assign unused_tokens = ^{clear_i, run_i, gap_len_i};
  end else begin : g_rd_tokens
    // the pixels, then junk while the frame runs; gap_q counts the junk
    logic [15:0] gap_q;
    logic in_pass;  // pixels of the pass remain
    assign in_pass    = rd_cnt_q < CW'(PerLane);
    assign rd_valid_o = run_i;
    assign rd_pixel_o = start_i | (run_i & in_pass);
    assign gap_done_o = run_i && !rd_pixel_o && gap_q + 16'd1 == gap_len_i;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        rd_cnt_q <= CW'(PerLane);
        gap_q    <= '0;
      end else if (clear_i) begin
        rd_cnt_q <= CW'(PerLane);
        gap_q    <= '0;
      end else if (rd_pixel_o) begin
        rd_cnt_q <= rd_idx + 1'b1;
        gap_q    <= '0;
      end else if (run_i && gap_q != '1) begin
        gap_q <= gap_q + 16'd1;
      end
    end
  end

  // (row, col) of lane i for the k-th pixel of a lane.
  function automatic logic [2*Log2N-1:0] pixel_rc(input logic [KW-1:0] k, input int unsigned lane, input logic cols);
    logic [Log2N-1:0] line, pos;
    line = Log2N'((32'(k) >> Log2N) * Lanes + lane);
    pos  = k[Log2N-1:0];
    pixel_rc = cols ? {pos, line} : {line, pos};
  endfunction

  // ---- tail and writer counters ----
  logic [KW-1:0] tail_k_q, wr_k_q;
  logic          tail_cols, wr_cols;
  if (!Tokens) begin : g_count_pass
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        tail_k_q <= '0;
        wr_k_q   <= '0;
      end else if (start_i) begin
        tail_k_q <= '0;
        wr_k_q   <= '0;
      end else begin
        if (tail_step_i) tail_k_q <= tail_k_q + 1'b1;
        if (write_i) wr_k_q <= wr_k_q + 1'b1;
      end
    end
    assign tail_cols = columns_i;
    assign wr_cols   = columns_i;
  end else begin : g_count_frame
    // PerLane is a power of two: the counts wrap at a pass's end
    logic tail_cols_q, wr_cols_q;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        tail_k_q    <= '0;
        wr_k_q      <= '0;
        tail_cols_q <= 1'b0;
        wr_cols_q   <= 1'b0;
      end else if (clear_i) begin
        tail_k_q    <= '0;
        wr_k_q      <= '0;
        tail_cols_q <= 1'b0;
        wr_cols_q   <= 1'b0;
      end else begin
        if (tail_step_i) begin
          tail_k_q <= tail_k_q + 1'b1;
          if (tail_k_q == KW'(PerLane - 1)) tail_cols_q <= ~tail_cols_q;
        end
        if (write_i) begin
          wr_k_q <= wr_k_q + 1'b1;
          if (wr_k_q == KW'(PerLane - 1)) wr_cols_q <= ~wr_cols_q;
        end
      end
    end
    assign tail_cols = tail_cols_q;
    assign wr_cols   = wr_cols_q;
  end
  assign last_o = write_i && wr_k_q == KW'(PerLane - 1);

  // Lane i's address at [i*Log2N +: Log2N] (flat vectors: yosys 0.23 reads no
  // multi-dimensional packed ports).
  for (genvar i = 0; i < Lanes; i++) begin : g_lane
    assign {rd_row_o[i*Log2N+:Log2N], rd_col_o[i*Log2N+:Log2N]}     = pixel_rc(rd_idx[KW-1:0], i, columns_i);
    assign {tail_row_o[i*Log2N+:Log2N], tail_col_o[i*Log2N+:Log2N]} = pixel_rc(tail_k_q, i, tail_cols);
    assign {wr_row_o[i*Log2N+:Log2N], wr_col_o[i*Log2N+:Log2N]}     = pixel_rc(wr_k_q, i, wr_cols);
  end
endmodule
