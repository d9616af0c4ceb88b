// The main of the LibTorch benchmarks: the product's allocator set-up, then Google Benchmark.
// RDH_BENCH_MMAP_LARGE=1 leaves blocks above 32 MiB to mmap, as glibc does by default, for
// bench/allocator_bench.sh's side-by-side.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "policy/allocator.h"

int main(int argc, char** argv) {
  const char* mmap_large = std::getenv("RDH_BENCH_MMAP_LARGE");
  rdh::policy::KeepTensorMemoryInProcess(mmap_large != nullptr && std::string(mmap_large) == "1");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
