// The register block: a plain synchronous bus (write: we_i, addr_i, wdata_i
// in one cycle; read: rdata_o combinational from addr_i), 32-bit words. The
// configuration is latched by the frame control at start (writes during a
// frame apply to the next one); the tables are written straight through and
// must not change during a frame. Word addresses (docs/architecture.md,
// "Registers"; testbench/top/ uses the same map):
//   0x00 W  CTRL        bit 0: start a frame
//   0x00 R  CTRL        bit 0: busy, bit 1: a frame has finished since reset
//   0x01 RW PLANES      0x02 RW MAX_ITER   0x03 RW CROP_LO   0x04 RW CROP_HI
//   0x05 RW N_PUPIL     0x06/07 RW TOL_SQ_N (low, high)
//   0x08/09 RW INV_NPUPIL (low, high; 41 bits, 40 fraction bits)
//   0x0A/0B R  STATUS (low, high) of the last frame (hls/params.hpp Status)
//   0x0C/0D R  METRIC of the last loop (low, high)
//   0x0E RW VARIANTS   bit 0: pupil-amplitude reset, bit 1: tilt start (GS variant units only)
//   0x0F RW RELAX      the relaxation r, Q1.16 (reset 0x10000: r = 1)
//   0x10 R  CYC_LOAD   0x11 R CYC_PASS_LAST   0x12 R CYC_PASS_MIN
//   0x13 R  CYC_PASS_MAX   0x14 R CYC_ITER_LAST   0x15 R CYC_UNLOAD
//   0x16/17 R CYC_FRAME (low, high)   0x18 R PASSES
//   0x19 RW RELAX_ESC  the escape relaxation, Q1.16; 0 (reset): off
//   0x1A RW ESC_SHIFT  the escape test's shift s, 0..63 (reset 2: q = 0.5)
//   0x1F R  ID: 'N' 'L' 'C' and log2 N, so a host can check the build
//   0x20 RW TBL_ADDR    transfer table word: step * N + bin (bit-reversed)
//   0x21 W  TBL_RE      0x22 W TBL_IM: writing IM stores {IM, RE} at
//                        TBL_ADDR and increments TBL_ADDR
//   0x28 RW PUPIL_ROW   0x29 W PUPIL_COMMIT: stores the staged row at
//                        PUPIL_ROW and increments PUPIL_ROW
//   0x30 + k W PUPIL_WORD k: bits 32k .. 32k + 31 of the staged row
//   0x40 + 2p / 0x41 + 2p RW TILT_W p (low, high), p = 0..7: the tilt
//                        start's weight of plane p, signed 64-bit, 40 fraction
//                        bits, |w| < 2^38 (hls/params.hpp KernelConfig)
module nlcwfs_regs #(
  parameter int unsigned Log2N    = 7,
  parameter int unsigned CoefW    = 18,
  parameter int unsigned MaxSteps = 9
) (
  input  logic                              clk_i,
  input  logic                              rst_ni,
  input  logic                              we_i,
  input  logic [7:0]                        addr_i,
  input  logic [31:0]                       wdata_i,
  output logic [31:0]                       rdata_o,
  // to the frame control
  output logic                              start_o,
  output logic [31:0]                       planes_o,
  output logic [31:0]                       max_iter_o,
  output logic [31:0]                       crop_lo_o,
  output logic [31:0]                       crop_hi_o,
  output logic [31:0]                       n_pupil_o,
  output logic [63:0]                       tol_sq_n_o,
  output logic [63:0]                       inv_npupil_o,
  output logic [31:0]                       variants_o,
  output logic [31:0]                       relax_o,
  output logic [31:0]                       relax_escape_o,
  output logic [31:0]                       escape_shift_o,
  output logic [8*64-1:0]                   tilt_w_o,
  // from the frame control
  input  logic                              busy_i,
  input  logic                              done_i,
  input  logic [63:0]                       status_i,
  input  logic                              metric_valid_i,
  input  logic [63:0]                       metric_i,
  input  logic [31:0]                       cyc_load_i,
  input  logic [31:0]                       cyc_pass_last_i,
  input  logic [31:0]                       cyc_pass_min_i,
  input  logic [31:0]                       cyc_pass_max_i,
  input  logic [31:0]                       cyc_iter_last_i,
  input  logic [31:0]                       cyc_unload_i,
  input  logic [63:0]                       cyc_frame_i,
  input  logic [31:0]                       passes_i,
  // table writes
  output logic                              tbl_we_o,
  output logic [$clog2(MaxSteps)+Log2N-1:0] tbl_addr_o,
  output logic [2*CoefW-1:0]                tbl_wdata_o,
  output logic                              pupil_we_o,
  output logic [Log2N-1:0]                  pupil_row_o,
  output logic [(1<<Log2N)-1:0]             pupil_wdata_o
);
  localparam int unsigned N = 1 << Log2N;
  localparam int unsigned Words = (N + 31) / 32;
  localparam int unsigned TW = $clog2(MaxSteps) + Log2N;

  logic [63:0]   status_q, metric_q;
  logic          finished_q;
  logic [CoefW-1:0] tbl_re_q;
  logic [Words*32-1:0] stage_q;

  assign start_o       = we_i && addr_i == 8'h00 && wdata_i[0];
  assign tbl_we_o      = we_i && addr_i == 8'h22;
  assign tbl_wdata_o   = {wdata_i[CoefW-1:0], tbl_re_q};
  assign pupil_we_o    = we_i && addr_i == 8'h29;
  assign pupil_wdata_o = stage_q[N-1:0];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      planes_o     <= '0;
      max_iter_o   <= 32'd20;
      crop_lo_o    <= '0;
      crop_hi_o    <= '0;
      n_pupil_o    <= '0;
      tol_sq_n_o   <= '0;
      inv_npupil_o <= '0;
      variants_o   <= '0;
      relax_o      <= 32'h0001_0000;
      relax_escape_o <= '0;
      escape_shift_o <= 32'd2;
      tilt_w_o     <= '0;
      tbl_addr_o   <= '0;
      tbl_re_q     <= '0;
      pupil_row_o  <= '0;
      stage_q      <= '0;
      status_q     <= '0;
      metric_q     <= '0;
      finished_q   <= 1'b0;
    end else begin
      if (we_i) begin
        unique case (addr_i)
          8'h01: planes_o <= wdata_i;
          8'h02: max_iter_o <= wdata_i;
          8'h03: crop_lo_o <= wdata_i;
          8'h04: crop_hi_o <= wdata_i;
          8'h05: n_pupil_o <= wdata_i;
          8'h06: tol_sq_n_o[31:0] <= wdata_i;
          8'h07: tol_sq_n_o[63:32] <= wdata_i;
          8'h08: inv_npupil_o[31:0] <= wdata_i;
          8'h09: inv_npupil_o[63:32] <= wdata_i;
          8'h0E: variants_o <= wdata_i;
          8'h0F: relax_o <= wdata_i;
          8'h19: relax_escape_o <= wdata_i;
          8'h1A: escape_shift_o <= wdata_i;
          8'h20: tbl_addr_o <= wdata_i[TW-1:0];
          8'h21: tbl_re_q <= wdata_i[CoefW-1:0];
          8'h22: tbl_addr_o <= tbl_addr_o + 1'b1;
          8'h28: pupil_row_o <= wdata_i[Log2N-1:0];
          8'h29: pupil_row_o <= pupil_row_o + 1'b1;
          default: begin
            for (int unsigned k = 0; k < Words; k++)
              if (32'(addr_i) == 32'h30 + k) stage_q[32*k+:32] <= wdata_i;
            for (int unsigned k = 0; k < 16; k++)
              if (32'(addr_i) == 32'h40 + k) tilt_w_o[32*k+:32] <= wdata_i;
          end
        endcase
      end
      if (done_i) begin
        status_q   <= status_i;
        finished_q <= 1'b1;
      end
      if (metric_valid_i) metric_q <= metric_i;
    end
  end

  always_comb begin
    unique case (addr_i)
      8'h00: rdata_o = {30'b0, finished_q, busy_i};
      8'h01: rdata_o = planes_o;
      8'h02: rdata_o = max_iter_o;
      8'h03: rdata_o = crop_lo_o;
      8'h04: rdata_o = crop_hi_o;
      8'h05: rdata_o = n_pupil_o;
      8'h06: rdata_o = tol_sq_n_o[31:0];
      8'h07: rdata_o = tol_sq_n_o[63:32];
      8'h08: rdata_o = inv_npupil_o[31:0];
      8'h09: rdata_o = inv_npupil_o[63:32];
      8'h0A: rdata_o = status_q[31:0];
      8'h0B: rdata_o = status_q[63:32];
      8'h0C: rdata_o = metric_q[31:0];
      8'h0D: rdata_o = metric_q[63:32];
      8'h0E: rdata_o = variants_o;
      8'h0F: rdata_o = relax_o;
      8'h10: rdata_o = cyc_load_i;
      8'h11: rdata_o = cyc_pass_last_i;
      8'h12: rdata_o = cyc_pass_min_i;
      8'h13: rdata_o = cyc_pass_max_i;
      8'h14: rdata_o = cyc_iter_last_i;
      8'h15: rdata_o = cyc_unload_i;
      8'h16: rdata_o = cyc_frame_i[31:0];
      8'h17: rdata_o = cyc_frame_i[63:32];
      8'h18: rdata_o = passes_i;
      8'h19: rdata_o = relax_escape_o;
      8'h1A: rdata_o = escape_shift_o;
      8'h1F: rdata_o = {8'h4E, 8'h4C, 8'h43, 8'(Log2N)};
      8'h20: rdata_o = 32'(tbl_addr_o);
      8'h28: rdata_o = 32'(pupil_row_o);
      default: begin
        rdata_o = '0;
        for (int unsigned k = 0; k < 16; k++)
          if (32'(addr_i) == 32'h40 + k) rdata_o = tilt_w_o[32*k+:32];
      end
    endcase
  end
endmodule
