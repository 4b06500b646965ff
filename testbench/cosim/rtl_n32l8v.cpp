// The RTL model of N = 32 with 8 lanes and the GS variant units (Vtop32l8v,
// rtl/nlcwfs_top.sv Verilated with Log2N = 5, Lanes = 8, VariantUnits = 1: 8 detector and
// phase words, 128 bits, a beat), built with NLCWFS_RTL_ALL_LANES only;
// see rtl_driver.hpp.
#include "Vtop32l8v.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l8v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt) {
  return run_frames<Vtop32l8v, 8>(t, frames, opt);
}

}  // namespace cosim
}  // namespace nlcwfs
