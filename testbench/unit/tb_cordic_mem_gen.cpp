// tb_cordic_mem_gen OUT_DIR NAME ITERS: the generator's .mem files
// (hls/gen/table_gen.hpp generate_tables + write_mem_files) for the design
// calculator's D/r0 = 4 setup (N = 32) with ITERS CORDIC iterations, the
// other widths at their defaults. The tail bench of a CORDIC depth the build
// does not generate (hls/CMakeLists.txt makes 16 only) loads
// OUT_DIR/NAME_cordic.mem. The same functions as nlcwfs_gen_tables, so the
// words are the C model's (fixedpoint/cordic_table.hpp).
#include <cstdio>
#include <exception>
#include <string>

#include "hls/gen/table_gen.hpp"
#include "model/design.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: tb_cordic_mem_gen OUT_DIR NAME ITERS\n");
    return 2;
  }
  try {
    nlcwfs::DesignInput in;
    in.d_r0 = 4.0;
    const nlcwfs::Design d = nlcwfs::paper_rule_design(in);  // N = 32, as default_dr4
    nlcwfs::hls::TableSpec t;
    t.setup.grid = nlcwfs::Grid{d.n, d.dx, in.wavelength};
    t.setup.diameter = in.diameter;
    t.setup.planes = d.planes();
    t.setup.detector_px = d.detector_px;
    t.cordic_iters = std::stoi(argv[3]);
    nlcwfs::hls::write_mem_files(nlcwfs::hls::generate_tables(t), argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tb_cordic_mem_gen: %s\n", e.what());
    return 1;
  }
  return 0;
}
