// Freed memory stays in the process (docs/results.md, "Study runner",
// "Threads and the allocator"). glibc gives a thread arena's freed top back
// to the kernel (madvise) and unmaps freed blocks above its mmap threshold;
// the next point's buffers then fault every page in again. With two workers
// that cost 2.3 s of kernel time per 128-point study against 0.1 s, and
// about 20% more CPU than one worker. Called once, first thing in main().
#pragma once

namespace nlcwfs::app {

void keep_freed_memory();

}  // namespace nlcwfs::app
