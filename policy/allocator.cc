#include "policy/allocator.h"

#include <malloc.h>

namespace rdh::policy {

void KeepTensorMemoryInProcess() {
  mallopt(M_MMAP_THRESHOLD,
          32 << 20);                   // the largest glibc accepts: blocks below come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and the heap is not trimmed back to the kernel
  mallopt(M_TOP_PAD, 64 << 20);        // grow it in large steps
}

}  // namespace rdh::policy
