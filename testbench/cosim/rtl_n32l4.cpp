// The RTL model of N = 32 with 4 lanes (Vtop32l4, rtl/nlcwfs_top.sv Verilated
// with Log2N = 5 and Lanes = 4: 4 detector and phase words a beat); see
// rtl_driver.hpp.
#include "Vtop32l4.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l4(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt) {
  RtlDriver<Vtop32l4, 4> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
