// Forward FFT: Log2N R2SDF decimation-in-frequency stages in a chain
// (nlcwfs_sdf_dif), the reader -> DIF_0 .. DIF_{nu-1} part of the C model's
// pass (hls/pass.hpp). Natural-order input, spectrum out in BIT-REVERSED bin
// order (hls/fft.hpp: no reorder buffer; the transfer table is stored
// bit-reversed).
//
// Formats (hls/params.hpp): input Data = fixed<DataW, 1>; stage s maps
// FwdData<s> to FwdData<s+1>, growing one integer bit (dropping one LSB)
// when bit s of FwdGrow is set; output Spectrum = FwdData<Log2N>, 1 +
// popcount(FwdGrow) integer bits. Bits of FwdGrow at and above Log2N are
// ignored (hls::Params' kAllStages = 32'hffffffff means every stage grows).
//
// Timing: a stage with delay L >= 4 (s <= Log2N - 3) is a twiddle stage,
// 1 + MulLatency cycles from input to output; the last two are 1 cycle. So
// the chain's registers are Log2N + MulLatency (Log2N - 2) cycles deep (22
// at N = 128), and with a gapless input the first valid output comes
// N - 1 + Log2N + MulLatency (Log2N - 2) cycles after the first input (the
// SDF's own N - 1 samples first: each stage drops its first L outputs):
// 45 at N = 32, 149 at N = 128 (tb_fft_chain asserts both). A pass of
// N^2 + 2 (N - 1) tokens gives N^2 + N - 1 valid outputs, the N^2 spectrum
// words first. MulLatency >= 3 (nlcwfs_cmul3).
//
// clear_i: one cycle at the start of a pass, nothing in flight, valid_i low.
// Tokens, first_i, first_o (docs/architecture.md, "Overlapped passes"): a
// valid first_i token restarts every stage as it reaches it, and first_o
// marks the pass's first real output; with Tokens = 1 the chain is a pure
// delay of tokens (no output dropped, junk zero), so a pass may follow the
// one before after a gap of N / 2 tokens or more with no clear_i.
// sat_odd_o: those of sat_cnt_o's events that belong to an odd pass since
// clear_i (pass 0 is the first first_i): each stage keeps its own pass
// parity, flipped at its first_o, since stages work on different passes
// at once; the frame control keeps one sum per parity ("slot").
// sat_cnt_o: saturation events in this cycle over all stages: at most 2 per
// twiddle stage and 4 per trivial stage, 2 Log2N + 4 in all, so
// $clog2(2 Log2N + 5) bits (5 bits at N = 128, 4 at N = 32).
module nlcwfs_fft_dif #(
  parameter int unsigned Log2N       = 7,
  parameter int unsigned DataW       = 18,
  parameter int unsigned CoefW       = 18,
  parameter logic [31:0] FwdGrow     = 32'hffff_ffff,
  parameter int unsigned MulLatency  = 3,
  parameter bit          Tokens      = 1'b0,
  parameter              TwiddleFile = ""
) (
  input  logic                             clk_i,
  input  logic                             rst_ni,
  input  logic                             clear_i,
  input  logic                             valid_i,
  input  logic                             first_i,
  input  logic [DataW-1:0]                 x_re_i,
  input  logic [DataW-1:0]                 x_im_i,
  output logic                             valid_o,
  output logic                             first_o,
  output logic [DataW-1:0]                 y_re_o,
  output logic [DataW-1:0]                 y_im_o,
  output logic [$clog2(2*Log2N+5)-1:0]     sat_cnt_o,
  output logic [$clog2(2*Log2N+5)-1:0]     sat_odd_o
);
  localparam int unsigned SatW = $clog2(2 * Log2N + 5);

  // Link s: the input of stage s (s = Log2N: the chain output).
  logic             v_l  [Log2N+1];
  logic [DataW-1:0] re_l [Log2N+1];
  logic [DataW-1:0] im_l [Log2N+1];
  logic [2:0]       sat_s [Log2N];
  logic             f_l  [Log2N+1];
  logic [Log2N-1:0] odd_s;  // stage s's output is of an odd pass

  assign v_l[0]  = valid_i;
  assign f_l[0]  = first_i;
  assign re_l[0] = x_re_i;
  assign im_l[0] = x_im_i;

  for (genvar s = 0; s < Log2N; s++) begin : g_stage
    nlcwfs_sdf_dif #(
      .Log2N      (Log2N),
      .Stage      (s),
      .DataW      (DataW),
      .CoefW      (CoefW),
      .Grow       (FwdGrow[s]),
      .MulLatency (MulLatency),
      .Tokens     (Tokens),
      .TwiddleFile(TwiddleFile)
    ) u_stage (
      .clk_i    (clk_i),
      .rst_ni   (rst_ni),
      .clear_i  (clear_i),
      .valid_i  (v_l[s]),
      .first_i  (f_l[s]),
      .x_re_i   (re_l[s]),
      .x_im_i   (im_l[s]),
      .valid_o  (v_l[s+1]),
      .first_o  (f_l[s+1]),
      .y_re_o   (re_l[s+1]),
      .y_im_o   (im_l[s+1]),
      .sat_cnt_o(sat_s[s])
    );
  end

  // Pass parity at each stage's output: flipped by its first_o, so the
  // output that carries first_o is already the new pass's.
  logic [Log2N-1:0] odd_q;
  for (genvar s = 0; s < Log2N; s++) begin : g_parity
    assign odd_s[s] = odd_q[s] ^ (v_l[s+1] & f_l[s+1]);
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) odd_q[s] <= 1'b1;
      else if (clear_i) odd_q[s] <= 1'b1;  // the first first_o makes pass 0 even
      else odd_q[s] <= odd_s[s];
    end
  end

  assign valid_o = v_l[Log2N];
  assign first_o = f_l[Log2N];
  assign y_re_o  = re_l[Log2N];
  assign y_im_o  = im_l[Log2N];

  always_comb begin
    sat_cnt_o = '0;
    sat_odd_o = '0;
    for (int unsigned s = 0; s < Log2N; s++) begin
      sat_cnt_o = sat_cnt_o + SatW'(sat_s[s]);
      if (odd_s[s]) sat_odd_o = sat_odd_o + SatW'(sat_s[s]);
    end
  end
endmodule
