// The RTL model of N = 32 with 4 lanes, the GS variant units and the passes overlapped
// (Vtop32l4vo, rtl/nlcwfs_top.sv Verilated with Log2N = 5, Lanes = 4,
// VariantUnits = 1, OverlapPasses = 1);
// see rtl_driver.hpp.
#include "Vtop32l4vo.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l4vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt) {
  RtlDriver<Vtop32l4vo, 4> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
