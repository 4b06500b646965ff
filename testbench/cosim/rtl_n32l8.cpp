// The RTL model of N = 32 with 8 lanes (Vtop32l8,
// rtl/nlcwfs_top.sv Verilated with Log2N = 5 and Lanes = 8: 8 detector and
// phase words, 128 bits, a beat), built with NLCWFS_RTL_ALL_LANES only;
// see rtl_driver.hpp.
#include "Vtop32l8.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l8(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt) {
  return run_frames<Vtop32l8, 8>(t, frames, opt);
}

}  // namespace cosim
}  // namespace nlcwfs
