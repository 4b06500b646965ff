// The RTL model of N = 32 with 2 lanes, the GS variant units and the passes
// overlapped (Vtop32l2vo, rtl/nlcwfs_top.sv Verilated with Log2N = 5, Lanes = 2,
// VariantUnits = 1, OverlapPasses = 1; built with NLCWFS_RTL_ALL_LANES only);
// see rtl_driver.hpp.
#include "Vtop32l2vo.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l2vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt) {
  RtlDriver<Vtop32l2vo, 2> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
