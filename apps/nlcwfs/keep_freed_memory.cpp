#include "apps/nlcwfs/keep_freed_memory.hpp"

#include <malloc.h>

namespace nlcwfs::app {

void keep_freed_memory() {
  // The largest threshold mallopt takes on 64-bit glibc is 32 MB (half its
  // heap size): every grid buffer of a study (at most a few MB) stays on the
  // heap. A trim threshold of 1 GB keeps a freed arena top for reuse. Both
  // change only where memory comes from, never a value.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace nlcwfs::app
