// The RTL model of N = 32 with 16 lanes (Vtop32l16,
// rtl/nlcwfs_top.sv Verilated with Log2N = 5 and Lanes = 16: 16 detector and
// phase words, 256 bits, a beat), built with NLCWFS_RTL_ALL_LANES only;
// see rtl_driver.hpp.
#include "Vtop32l16.h"
#include "rtl_driver.hpp"
#include "rtl_models.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32l16(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt) {
  return run_frames<Vtop32l16, 16>(t, frames, opt);
}

}  // namespace cosim
}  // namespace nlcwfs
