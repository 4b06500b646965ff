// The RTL model of N = 128 with the passes overlapped (Vtop128o, rtl/nlcwfs_top.sv
// Verilated with Log2N = 7, VariantUnits = 1, OverlapPasses = 1; built with
// NLCWFS_RTL_OVERLAP_128 only);
// see rtl_driver.hpp.
#include "Vtop128o.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n128o(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt) {
  RtlDriver<Vtop128o, 1> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
