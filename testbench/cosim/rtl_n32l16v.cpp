// The RTL model of N = 32 with 16 lanes and the GS variant units (Vtop32l16v,
// rtl/nlcwfs_top.sv Verilated with Log2N = 5, Lanes = 16, VariantUnits = 1: 16 detector and
// phase words, 256 bits, a beat), built with NLCWFS_RTL_ALL_LANES only;
// see rtl_driver.hpp.
#include "Vtop32l16v.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l16v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt) {
  return run_frames<Vtop32l16v, 16>(t, frames, opt);
}

}  // namespace cosim
}  // namespace nlcwfs
