// What an indexed bag buys on a large file: `bag info` from the summary against reading the
// file whole (what it had to do before the summary), on a 1 GiB recording; and the writer's cost
// per MiB with each compression, on payloads like a run's (world states, actions: small float
// records; weights: large float blobs).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "nodes/inspect/mcap.h"

namespace {

using rdh::nodes::inspect::McapCompression;
using rdh::nodes::inspect::McapWriter;
using rdh::nodes::inspect::McapWriterOptions;

// Float32 values as a run's messages hold them: positions and weights near zero, with noise.
std::vector<uint8_t> FloatPayload(size_t bytes, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> value(0.0f, 0.3f);
  std::vector<uint8_t> out(bytes);
  for (size_t i = 0; i + 4 <= bytes; i += 4) {
    const float v = value(rng);
    std::memcpy(out.data() + i, &v, 4);
  }
  return out;
}

std::filesystem::path Scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("rdh_bag_bench_" + std::to_string(getpid()) + "_" + name);
}

// A 1 GiB recording, written once: 2048 weights messages of 512 KiB, with 200 small messages
// on two other channels between each, uncompressed (the file's size is what a reader meets).
const std::filesystem::path& LargeFile() {
  static const std::filesystem::path file = [] {
    const std::filesystem::path f = Scratch("1gib.mcap");
    McapWriterOptions o;
    o.compression = McapCompression::kNone;
    McapWriter w(f, o);
    const uint16_t weights =
        w.AddChannel("/learner/policy_weights", "rdhnet_msgs/msg/PolicyWeights", "", "");
    const uint16_t world = w.AddChannel("/world/state", "rdhnet_msgs/msg/WorldState", "", "");
    const uint16_t action = w.AddChannel("/agent_0/action", "rdhnet_msgs/msg/Action", "", "");
    const std::vector<uint8_t> blob = FloatPayload(512 << 10, 1), small = FloatPayload(200, 2);
    uint64_t t = 1'000'000'000;
    for (uint32_t i = 0; i < 2048; ++i) {
      w.Write(weights, i, t, t, blob);
      for (uint32_t k = 0; k < 100; ++k) {
        t += 1000;
        w.Write(world, i * 100 + k, t, t, small);
        w.Write(action, i * 100 + k, t, t, small);
      }
    }
    w.Close();
    std::atexit([] { std::filesystem::remove(Scratch("1gib.mcap")); });
    return f;
  }();
  return file;
}

void BM_BagInfoFromSummary(benchmark::State& state) {
  const std::filesystem::path& f = LargeFile();
  for (auto _ : state) benchmark::DoNotOptimize(rdh::nodes::inspect::ReadMcapSummary(f));
  state.counters["file_MiB"] = std::filesystem::file_size(f) / 1048576.0;
}
BENCHMARK(BM_BagInfoFromSummary)->Unit(benchmark::kMillisecond);

void BM_BagInfoReadingWhole(benchmark::State& state) {
  const std::filesystem::path& f = LargeFile();
  for (auto _ : state) benchmark::DoNotOptimize(rdh::nodes::inspect::ReadMcap(f).info.messages);
  state.counters["file_MiB"] = std::filesystem::file_size(f) / 1048576.0;
}
BENCHMARK(BM_BagInfoReadingWhole)->Unit(benchmark::kMillisecond)->Iterations(3);

// The writer on 64 MiB of a run's mix (a 512 KiB weights message per 100 small ones, as above):
// MiB/s in, and the file's size against the payload's.
void BM_BagWrite(benchmark::State& state) {
  const auto compression = static_cast<McapCompression>(state.range(0));
  const std::vector<uint8_t> blob = FloatPayload(512 << 10, 1), small = FloatPayload(200, 2);
  const std::filesystem::path f = Scratch("write.mcap");
  double payload = 0, written = 0;
  for (auto _ : state) {
    McapWriterOptions o;
    o.compression = compression;
    McapWriter w(f, o);
    const uint16_t weights =
        w.AddChannel("/learner/policy_weights", "rdhnet_msgs/msg/PolicyWeights", "", "");
    const uint16_t world = w.AddChannel("/world/state", "rdhnet_msgs/msg/WorldState", "", "");
    uint64_t t = 1;
    payload = 0;
    for (uint32_t i = 0; i < 120; ++i) {
      w.Write(weights, i, t, t, blob);
      payload += blob.size();
      for (uint32_t k = 0; k < 100; ++k) {
        ++t;
        w.Write(world, i * 100 + k, t, t, small);
        payload += small.size();
      }
    }
    w.Close();
    written = static_cast<double>(std::filesystem::file_size(f));
  }
  std::filesystem::remove(f);
  state.SetBytesProcessed(static_cast<int64_t>(payload) * state.iterations());
  state.counters["file_over_payload"] = written / payload;
}
BENCHMARK(BM_BagWrite)
    ->ArgName("compression")
    ->Arg(static_cast<int>(McapCompression::kNone))
    ->Arg(static_cast<int>(McapCompression::kZstd))
    ->Arg(static_cast<int>(McapCompression::kLz4))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
