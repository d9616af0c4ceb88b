#pragma once
// Keeps freed tensor memory in the process instead of handing it back to the kernel.
//
// glibc serves blocks above its mmap threshold (dynamic, from 128 KiB) with fresh mappings and
// unmaps them on free, so every CEM iteration's multi-MB candidate tensors fault their pages in
// again. On the virtual machines this project is measured on a page fault costs ~10 us, which
// made a small COMIX gradient step 15x slower (79 ms vs 5 ms, bench/RESULTS.md). Call once at the
// start of every process that runs networks.
namespace rdh::policy {

void KeepTensorMemoryInProcess();

}  // namespace rdh::policy
