// Transfer multiply: every spectrum bin times the 1-D transfer factor of the
// current plane-to-plane step, the MUL process of the C model's pass
// (hls/pass.hpp): y = quantise_complex<Spectrum>(cmul4(x, h[step][bin])),
// then LatencyLine(kMulLatency). Bit for bit, one sample per clock.
//
// Bins arrive in the DIF's bit-reversed order and the table is stored in
// that order (hls/gen/table_gen.hpp), so the bin index is simply the count
// of valid inputs since clear_i, mod N (the C model's mul_count & (N - 1)).
//
// Formats (hls/params.hpp): x and y Spectrum = fixed<DataW, SpecInt>; h
// Coef = fixed<CoefW, 2> (1.0 exact). x h is exact with CoefW - 2 more
// fraction bits than x (nlcwfs_cmul3: 3 DSP48E2, data pre-sum DataW + 1
// bits, coefficient pre-sums CoefW bits since |h_re|, |h_im| <= 1, see
// there), so the one rounding (AP_RND_CONV, AP_SAT, counted) drops
// CoefW - 2 bits into DataW bits. SpecInt changes no bit; it is range-checked.
//
// Table RAM: MaxSteps x N words (hls::Params kMaxPlanes + 1 = 9 steps),
// address step * N + bin = {step, bin}, step-major as <cfg>_transfer.mem.
// Word layout = that file's line: {im, re}, each part CoefW bits two's
// complement in HexW = 4 ceil(CoefW / 4) bits (zero pad above each part;
// for CoefW = 18 a line is 40 bits), so that TransferFile (optional,
// $readmemh; "" = no initial contents) loads as written. The write port
// takes the parts unpadded: tbl_wdata_i = {im, re}, 2 CoefW bits, at
// tbl_addr_i = step * N + bin, one word per clock when tbl_we_i. Write the
// table only between passes: the last write at least one cycle before
// clear_i (the read of bin 0 happens in the clear_i cycle). Synthesis drops
// the pad bits (never read, always written zero).
//
// Timing: the RAM read has one cycle of latency; it is absorbed by reading
// at the NEXT bin (cnt_d) every clock, so that h is ready, registered, in
// the cycle its sample arrives, and goes straight into the multiplier's
// first register stage. Output visible 1 + MulLatency cycles after the
// input (the C model: one register, then LatencyLine(MulLatency)).
// step_i must be stable from the clear_i cycle to the pass's last valid
// input; clear_i: one cycle, nothing in flight, valid_i low (asserted);
// it resets the bin count.
// sat_cnt_o: events of this cycle's output, 0 .. 2 (re and im).
//
// Tokens = 1 (the overlapped passes, docs/architecture.md, "Overlapped
// passes"): no clear_i between passes. A valid first_i token is bin 0 of a
// pass of PassLen real tokens; it latches step_i, which is then the step of
// the pass the reader is on, for the whole pass; the tokens after the
// PassLen real ones are junk (zero) until the next first_i. The read-ahead
// cannot know that the next token restarts, so after a pass's last real
// token the table is read at {step_i, 0}: the next pass's bin 0 is ready
// when its first token comes, and a junk token, zero, gives a zero product
// whatever the factor. first_o comes with the output of the first_i token.
module nlcwfs_transfer_mul #(
  parameter int unsigned Log2N        = 7,
  parameter int unsigned DataW        = 18,
  parameter int unsigned CoefW        = 18,
  parameter int unsigned SpecInt      = 8,
  parameter int unsigned MaxSteps     = 9,
  parameter int unsigned MulLatency   = 3,
  parameter bit          Tokens       = 1'b0,
  parameter int unsigned PassLen      = 1 << (2 * Log2N),  // real tokens a pass (Tokens = 1)
  parameter              TransferFile = ""
) (
  input  logic                                clk_i,
  input  logic                                rst_ni,
  input  logic                                clear_i,
  input  logic [$clog2(MaxSteps)-1:0]         step_i,
  input  logic                                valid_i,
  input  logic                                first_i,
  input  logic [DataW-1:0]                    x_re_i,
  input  logic [DataW-1:0]                    x_im_i,
  output logic                                valid_o,
  output logic                                first_o,
  output logic [DataW-1:0]                    y_re_o,
  output logic [DataW-1:0]                    y_im_o,
  output logic [1:0]                          sat_cnt_o,
  input  logic                                tbl_we_i,
  input  logic [$clog2(MaxSteps)+Log2N-1:0]   tbl_addr_i,
  input  logic [2*CoefW-1:0]                  tbl_wdata_i
);
  localparam int unsigned StepW = $clog2(MaxSteps);
  localparam int unsigned AddrW = StepW + Log2N;
  localparam int unsigned Depth = MaxSteps << Log2N;
  localparam int unsigned HexW  = 4 * ((CoefW + 3) / 4);
  localparam int unsigned PadW  = HexW - CoefW;
  localparam int unsigned ProdW = DataW + CoefW + 2;  // nlcwfs_cmul3 result
  localparam int unsigned Drop  = CoefW - 2;

  if (SpecInt < 1 || SpecInt > Log2N + 1) begin : g_bad_format
    $error("nlcwfs_transfer_mul: SpecInt = %0d, the spectrum has 1 .. 1 + Log2N integer bits", SpecInt);
  end

`ifndef SYNTHESIS
  // Assertions only once out of reset (inputs may be anything during it).
  logic alive_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) alive_q <= 1'b0;
    else alive_q <= 1'b1;
  end
  always_ff @(posedge clk_i) begin
    assert (!alive_q || !(clear_i && valid_i)) else $error("nlcwfs_transfer_mul: valid_i in the clear_i cycle");
    assert (!alive_q || !valid_i || int'(step_i) < MaxSteps) else $error("nlcwfs_transfer_mul: step_i = %0d >= MaxSteps", step_i);
    assert (!alive_q || !tbl_we_i || int'(tbl_addr_i) < Depth) else $error("nlcwfs_transfer_mul: tbl_addr_i out of range");
  end
`endif

  // ---- the read-ahead address: the next token's {step, bin} ----
  logic [AddrW-1:0] rd_addr;
  if (!Tokens) begin : g_clear
    // bin count (mul_count & (N - 1)) from clear_i
    logic [Log2N-1:0] cnt_q, cnt_d;
    always_comb begin
      cnt_d = cnt_q;
      if (clear_i) cnt_d = '0;
      else if (valid_i) cnt_d = cnt_q + Log2N'(1);
    end
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) cnt_q <= '0;
      else cnt_q <= cnt_d;
    end
    assign rd_addr = {step_i, cnt_d};
    logic unused_first;
    assign unused_first = first_i;
  end else begin : g_tokens
    // index of the next real token of the pass (mul_j), live while some remain
    localparam int unsigned KW = $clog2(PassLen + 1);
    logic [KW-1:0]    k_q, k_x, k_d;
    logic             live_q, live_x, live_d;
    logic [StepW-1:0] step_q, step_x;
    assign k_x    = first_i ? '0 : k_q;
    assign live_x = first_i | live_q;
    assign step_x = first_i ? step_i : step_q;
    always_comb begin
      k_d    = k_q;
      live_d = live_q;
      if (valid_i && live_x) begin
        k_d    = k_x + KW'(1);
        live_d = k_x + KW'(1) < KW'(PassLen);
      end
    end
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        k_q    <= '0;
        live_q <= 1'b0;
        step_q <= '0;
      end else if (clear_i) begin
        k_q    <= '0;
        live_q <= 1'b0;
      end else begin
        k_q    <= k_d;
        live_q <= live_d;
        if (valid_i && first_i) step_q <= step_i;
      end
    end
    assign rd_addr = live_d ? {valid_i ? step_x : step_q, k_d[Log2N-1:0]} : {step_i, Log2N'(0)};
  end

  // ---- table RAM: one write port, one registered read port ----
  logic [2*HexW-1:0] tbl_q [Depth];
  if (TransferFile != "") begin : g_init
    initial $readmemh(TransferFile, tbl_q);
  end

  logic [2*HexW-1:0] wr_word, h_q;
  if (PadW > 0) begin : g_pad
    assign wr_word = {{PadW{1'b0}}, tbl_wdata_i[2*CoefW-1:CoefW], {PadW{1'b0}}, tbl_wdata_i[CoefW-1:0]};
  end else begin : g_nopad
    assign wr_word = tbl_wdata_i;
  end

  always_ff @(posedge clk_i) begin
    if (tbl_we_i) tbl_q[tbl_addr_i] <= wr_word;
    h_q <= tbl_q[rd_addr];
  end

  logic [CoefW-1:0] h_re, h_im;
  assign h_re = h_q[CoefW-1:0];
  assign h_im = h_q[HexW+CoefW-1:HexW];

`ifndef SYNTHESIS
  if (PadW > 0) begin : g_pad_check
    logic pad_nonzero;
    assign pad_nonzero = |{h_q[2*HexW-1:HexW+CoefW], h_q[HexW-1:CoefW]};
    always_ff @(posedge clk_i) begin
      assert (!alive_q || !valid_i || !pad_nonzero)
      else $error("nlcwfs_transfer_mul: table word with non-zero pad bits (%s)", TransferFile);
    end
  end
`endif

  // ---- multiply, valid (and first) alongside, round ----
  logic [MulLatency-1:0] first_pipe;
  nlcwfs_valid_pipe #(.Depth(MulLatency)) u_first_pipe (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(valid_i & first_i),
    .valid_o(first_pipe)
  );
  logic             v_mul;
  logic [ProdW-1:0] p_re, p_im;
  nlcwfs_cmul3 #(
    .AW     (DataW),
    .BW     (CoefW),
    .Latency(MulLatency),
    .ConjB  (1'b0)
  ) u_mul (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(valid_i),
    .a_re_i (x_re_i),
    .a_im_i (x_im_i),
    .b_re_i (h_re),
    .b_im_i (h_im),
    .valid_o(v_mul),
    .p_re_o (p_re),
    .p_im_o (p_im)
  );

  logic [DataW-1:0] q_re, q_im;
  logic [1:0]       q_sat;
  nlcwfs_round_sat_c #(.InW(ProdW), .Drop(Drop), .OutW(DataW), .Signed(1'b1)) u_q (
    .x_re_i(p_re), .x_im_i(p_im), .y_re_o(q_re), .y_im_o(q_im), .sat_cnt_o(q_sat)
  );

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_o   <= 1'b0;
      first_o   <= 1'b0;
      y_re_o    <= '0;
      y_im_o    <= '0;
      sat_cnt_o <= '0;
    end else begin
      valid_o   <= v_mul;
      first_o   <= first_pipe[MulLatency-1];
      y_re_o    <= q_re;
      y_im_o    <= q_im;
      sat_cnt_o <= v_mul ? q_sat : 2'd0;
    end
  end
endmodule
