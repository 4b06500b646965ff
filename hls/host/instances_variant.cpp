// Kernel instances with the GS variant units (pupil-amplitude reset, relaxed
// replacement; hls/params.hpp VariantParams) at the default widths, for every
// size of host_instances_default(): the default GsConfig runs on them.
#include "hls/host/host_run.hpp"

namespace nlcwfs {
namespace hls {

std::vector<KernelInstance> host_instances_variant() {
  return {instance_of<VariantParams<32>>(), instance_of<VariantParams<64>>(), instance_of<VariantParams<128>>(),
          instance_of<VariantParams<256>>(), instance_of<VariantParams<512>>()};
}

}  // namespace hls
}  // namespace nlcwfs
