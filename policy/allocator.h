#pragma once
// Keeps freed tensor memory in the process instead of handing it back to the kernel.
//
// glibc serves large blocks with fresh mappings and unmaps them on free, so every CEM iteration's
// candidate tensors, and every gradient step's activations, fault their pages in again and are
// zeroed by the kernel. On the virtual machines this project is measured on a page fault costs
// ~10 us, which made a small COMIX gradient step 15x slower (79 ms vs 5 ms) and a cn10 step, whose
// largest blocks are 100+ MB, 3.8x slower (bench/RESULTS.md). Call once at the start of every
// process that runs networks. The process then keeps the heap of its largest step: a trainer needs
// it again at every step.
namespace rdh::policy {

// Every block from the heap, none from mmap(2), and the heap never trimmed. `mmap_large` true
// restores glibc's default for blocks above 32 MiB (their own mapping each): only for the
// benchmark that measures the difference.
void KeepTensorMemoryInProcess(bool mmap_large = false);

// Hands the heap's free pages back to the kernel (malloc_trim), for after a one-off peak that the
// heap would otherwise keep for good: saving or loading a checkpoint holds the replay buffer twice
// (a resumed pp10 trainer stayed at 3.4 GiB instead of 1.3). The next gradient step faults its
// working set in once.
void ReleaseFreedMemory();

}  // namespace rdh::policy
