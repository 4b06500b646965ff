// The CORDIC angle table, a ROM loaded by $readmemh from the generator's
// <cfg>_cordic.mem (hls/gen/table_gen.hpp write_mem_files): a // comment
// line, then Iters words atan(2^-i) / (2 pi) in turns with B = AngleW +
// AngleGuard fraction bits (fixedpoint/cordic_table.hpp cordic_angle_raw),
// then the 1/K_n gain word and the 1/K_n^2 word (used by the load and the
// relaxed replacement, not here: the array has room for them so that the
// file fills it exactly). Every word is read at a fixed
// address, so synthesis folds the table into the adders as constants.
// The file name is an untyped parameter: yosys 0.23 does not parse
// `parameter string`. CordicFile must be set (nlcwfs_tail passes it on).
module nlcwfs_cordic_rom #(
  parameter int unsigned Iters      = 16,
  parameter int unsigned B          = 20,
  parameter              CordicFile = ""
) (
  output logic [Iters*B-1:0] angles_o  // word i at [i*B +: B]
);
  logic [B-1:0] rom [Iters+2];
  if (CordicFile != "") begin : g_load
    initial begin
      $readmemh(CordicFile, rom);
    end
  end else begin : g_blank
    // No file: an all-zero table (never a working unit). It keeps the
    // default elaboration legal: yosys's read_verilog elaborates every module
    // with its default parameters before the top overrides them.
    initial begin
      for (int unsigned i = 0; i <= Iters + 1; i++) rom[i] = '0;
    end
  end

  for (genvar i = 0; i < Iters; i++) begin : g_word
    assign angles_o[i*B+:B] = rom[i];
  end
endmodule
