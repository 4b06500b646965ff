// The RTL model of N = 128 with 4 lanes and the passes overlapped (Vtop128l4o,
// rtl/nlcwfs_top.sv Verilated with Log2N = 7, Lanes = 4, VariantUnits = 1,
// OverlapPasses = 1; built with NLCWFS_RTL_OVERLAP_128 only);
// see rtl_driver.hpp.
#include "Vtop128l4o.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n128l4o(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt) {
  RtlDriver<Vtop128l4o, 4> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
