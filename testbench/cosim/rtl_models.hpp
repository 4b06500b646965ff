// The Verilated RTL models this build holds, one per grid size (the sizes are
// listed in testbench/CMakeLists.txt, NLCWFS_RTL_TOPS and NLCWFS_RTL_LANE_TOPS).
#pragma once

#include "cosim.hpp"

namespace nlcwfs {
namespace cosim {

std::vector<RtlResult> run_rtl_n32(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                   const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                    const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l4(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l4v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                      const RtlOptions& opt);
// Built with NLCWFS_RTL_ALL_LANES only (testbench/CMakeLists.txt).
std::vector<RtlResult> run_rtl_n32l2(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l2v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                      const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l8(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l8v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                      const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l16(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                      const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l16v(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt);
// The overlapped tops (OverlapPasses), with the GS variant units.
std::vector<RtlResult> run_rtl_n32vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l4vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt);
// Built with NLCWFS_RTL_ALL_LANES only.
std::vector<RtlResult> run_rtl_n32l2vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l8vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n32l16vo(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                        const RtlOptions& opt);
// Built with NLCWFS_RTL_OVERLAP_128 only.
std::vector<RtlResult> run_rtl_n128o(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                     const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n128l4o(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                       const RtlOptions& opt);
std::vector<RtlResult> run_rtl_n128(const hls::TableWords& t, const std::vector<RtlFrame>& frames,
                                    const RtlOptions& opt);

}  // namespace cosim
}  // namespace nlcwfs
