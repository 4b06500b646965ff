// The RTL model of N = 32 with the GS variant units and the passes overlapped (Vtop32vo,
// rtl/nlcwfs_top.sv Verilated with Log2N = 5, VariantUnits = 1, OverlapPasses = 1);
// see rtl_driver.hpp.
#include "Vtop32vo.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt) {
  RtlDriver<Vtop32vo, 1> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
