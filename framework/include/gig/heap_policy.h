// gig::KeepLargeBlocksInTheHeap: the heap policy of the gig program (and of
// the benchmarks that time what it does), set once at the start of main.
//
// glibc gives blocks above its mmap threshold their own pages and returns
// them to the kernel when freed (and trims a heap top past 2× the threshold),
// so every dense n × n matrix of a large network (8 MB at 1,000 robots) is
// faulted in page by page again: 180,000 page faults and 0.9 s of system
// time in a 1,000-robot step (docs/performance.md). Keeping blocks up to
// 32 MiB (glibc's own largest threshold: matrices of up to 2,048 robots) in
// the heap, and up to 128 MiB of its free top, reuses them; larger blocks
// are mapped as before, so the largest networks keep no more memory. The
// user's own choice (GLIBC_TUNABLES glibc.malloc.*, MALLOC_*_ variables)
// is left alone. A library never calls it: the heap is its host's.
#pragma once

#include "gig/plugin_object.h"

namespace gig {

GIG_API void KeepLargeBlocksInTheHeap();

}  // namespace gig
