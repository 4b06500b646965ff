// The RTL model of N = 128 (Vtop128, rtl/nlcwfs_top.sv Verilated with Log2N =
// 7, VariantUnits = 1 (the default method) and the generator's tables of
// that size); see rtl_driver.hpp.
#include "Vtop128.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n128(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                   const RtlOptions& opt) {
  RtlDriver<Vtop128> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
