// The main of the LibTorch benchmarks: the product's allocator set-up, then Google Benchmark.
#include <benchmark/benchmark.h>

#include "policy/allocator.h"

int main(int argc, char** argv) {
  rdh::policy::KeepTensorMemoryInProcess();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
