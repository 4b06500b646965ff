// The RTL model of N = 32 with 4 lanes and the GS variant units (Vtop32l4v,
// rtl/nlcwfs_top.sv Verilated with Log2N = 5, Lanes = 4, VariantUnits = 1);
// see rtl_driver.hpp.
#include "Vtop32l4v.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l4v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                      const RtlOptions& opt) {
  RtlDriver<Vtop32l4v, 4> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
