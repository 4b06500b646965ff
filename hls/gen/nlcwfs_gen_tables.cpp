// nlcwfs_gen_tables OUT_DIR: writes the kernel's constant tables for the
// built-in configurations, as C++ headers (OUT_DIR/<name>.hpp, compiled into
// tests/hls/test_hls_tables.cpp) and $readmemh files (OUT_DIR/<name>_*.mem,
// for rtl/). Run by CMake at build time (hls/CMakeLists.txt).
//
// Configurations: the design calculator's defaults (model/design.hpp) at
// D/r0 = 8 (N = 128, the default reconstruction), and D/r0 = 4 at N = 32 with
// the paper's rule as printed (paper_rule_design: the N = 32 RTL tops' size;
// the design's own D/r0 = 4 grid is 64), four symmetric planes, default
// widths (hls/params.hpp), tol 6 nm (GsConfig::kDefaultTol), 20 loops. Any
// other setup gets its tables at run time from the same generate_tables().
// Also the twiddle tables alone for every N from 32 to 512 at 18-bit
// coefficients (n<N>_c18_twiddle.mem), for RTL builds at any size.
#include <cstdio>
#include <exception>
#include <string>

#include "hls/gen/table_gen.hpp"
#include "model/design.hpp"

namespace {

nlcwfs::hls::TableSpec spec_for(double d_r0, bool paper_rule) {
  nlcwfs::DesignInput in;
  in.d_r0 = d_r0;
  const nlcwfs::Design d = paper_rule ? nlcwfs::paper_rule_design(in) : nlcwfs::design_sensor(in);
  nlcwfs::hls::TableSpec t;
  t.setup.grid = nlcwfs::Grid{d.n, d.dx, in.wavelength};
  t.setup.diameter = in.diameter;
  t.setup.planes = d.planes();
  t.setup.detector_px = d.detector_px;
  return t;  // widths, tol, max_iter: the defaults
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: nlcwfs_gen_tables OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    const struct {
      const char* name;
      double d_r0;
      bool paper_rule;
    } configs[] = {{"default_dr8", 8.0, false}, {"default_dr4", 4.0, true}};
    for (const auto& c : configs) {
      const nlcwfs::hls::TableWords t = nlcwfs::hls::generate_tables(spec_for(c.d_r0, c.paper_rule));
      nlcwfs::hls::write_cpp_tables(t, dir + "/" + c.name + ".hpp", c.name);
      nlcwfs::hls::write_mem_files(t, dir, c.name);
    }
    for (int n = 32; n <= 512; n *= 2) nlcwfs::hls::write_twiddle_mem(n, 18, dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nlcwfs_gen_tables: %s\n", e.what());
    return 1;
  }
  return 0;
}
