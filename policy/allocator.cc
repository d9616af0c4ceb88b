#include "policy/allocator.h"

#include <malloc.h>

namespace rdh::policy {

void KeepTensorMemoryInProcess(bool mmap_large) {
  // Below 32 MiB (the largest threshold glibc accepts) blocks come from the heap either way; above
  // it only M_MMAP_MAX 0 keeps them there. Should the heap fail to grow, glibc still maps.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_MMAP_MAX, mmap_large ? 65536 : 0);  // 65536: glibc's default
  mallopt(M_TRIM_THRESHOLD, -1);                // -1: the heap is never trimmed back to the kernel
  mallopt(M_TOP_PAD, 64 << 20);                 // and grows in large steps
}

void ReleaseFreedMemory() { malloc_trim(0); }

}  // namespace rdh::policy
