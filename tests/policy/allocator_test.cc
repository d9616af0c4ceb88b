// The allocator set-up (policy/allocator.h): a large team's biggest tensors come from the heap,
// not from a mapping of their own, and the heap keeps their pages when they are freed, so the
// next gradient step finds them there instead of faulting them in again; after a one-off peak
// (a checkpoint) ReleaseFreedMemory hands them back.
#include "policy/allocator.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <torch/torch.h>
#include <unistd.h>

#include <fstream>

namespace rdh::policy {
namespace {

torch::Tensor FloatsOfMiB(int64_t mib) { return torch::empty({mib << 18}); }  // 4-byte floats

int64_t ResidentMiB() {
  std::ifstream statm("/proc/self/statm");
  int64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * ::sysconf(_SC_PAGESIZE) >> 20;
}

TEST(AllocatorTest, BlocksAbove32MiBComeFromTheHeapWhichKeepsThemUntilAskedToRelease) {
  KeepTensorMemoryInProcess();
  const size_t mapped = mallinfo2().hblks;
  torch::Tensor big = FloatsOfMiB(64);
  EXPECT_EQ(mallinfo2().hblks, mapped) << "a 64 MiB tensor got a mapping of its own";
  const size_t heap = mallinfo2().arena;
  big = torch::Tensor();
  EXPECT_EQ(mallinfo2().arena, heap) << "the heap was trimmed when the tensor was freed";

  // After a one-off peak the free pages go back to the kernel on request.
  torch::Tensor peak = FloatsOfMiB(256).fill_(1.0f);  // touched: resident
  const int64_t resident = ResidentMiB();
  peak = torch::Tensor();
  EXPECT_GE(ResidentMiB(), resident - 16) << "freed pages left the process before they were asked";
  ReleaseFreedMemory();
  EXPECT_LE(ResidentMiB(), resident - 200) << "the freed 256 MiB stayed resident";

  // The control: glibc's default for such blocks (RDH_BENCH_MMAP_LARGE=1 in the benchmarks) maps
  // one larger than all the heap holds free.
  KeepTensorMemoryInProcess(/*mmap_large=*/true);
  torch::Tensor mapped_one = FloatsOfMiB(512);
  EXPECT_EQ(mallinfo2().hblks, mapped + 1);
  mapped_one = torch::Tensor();
  EXPECT_EQ(mallinfo2().hblks, mapped);
  KeepTensorMemoryInProcess();
}

}  // namespace
}  // namespace rdh::policy
