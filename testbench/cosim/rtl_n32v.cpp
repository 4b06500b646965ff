// The RTL model of N = 32 with the GS variant units (Vtop32v, rtl/nlcwfs_top.sv
// Verilated with Log2N = 5, VariantUnits = 1 and the generator's tables of
// that size); see rtl_driver.hpp.
#include "Vtop32v.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                   const RtlOptions& opt) {
  RtlDriver<Vtop32v> d(opt);
  std::vector<RtlResult> r;
  for (const RtlFrame& f : frames) r.push_back(d.run(t, f));
  return r;
}

}  // namespace cosim
}  // namespace nlcwfs
