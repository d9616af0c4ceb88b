// The weights stream's reassembly, without a network.
#include "nodes/runtime/weights_stream.h"

#include <gtest/gtest.h>

namespace rdh::nodes {
namespace {

// The chunks PublishWeights would write for `blob`.
std::vector<msg::PolicyWeights> Chunks(uint64_t version, std::string& arch,
                                       std::vector<uint8_t>& blob) {
  std::vector<msg::PolicyWeights> out;
  const uint32_t total = blob.size(),
                 n = std::max<uint32_t>(1, (total + kWeightsChunkBytes - 1) / kWeightsChunkBytes);
  for (uint32_t c = 0; c < n; ++c) {
    msg::PolicyWeights m{};
    m.version = version;
    m.architecture = arch.data();
    m.chunk = c;
    m.num_chunks = n;
    m.total_size = total;
    m.data._buffer = blob.data() + c * kWeightsChunkBytes;
    m.data._length = std::min(kWeightsChunkBytes, total - c * kWeightsChunkBytes);
    out.push_back(m);
  }
  return out;
}

std::vector<uint8_t> Blob(size_t n) {
  std::vector<uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(i * 13 + 1);
  return b;
}

TEST(WeightsAssemblerTest, ReassemblesChunksInAnyOrder) {
  std::string arch = "net/1";
  std::vector<uint8_t> blob = Blob(2 * kWeightsChunkBytes + 123);
  auto chunks = Chunks(7, arch, blob);
  ASSERT_EQ(chunks.size(), 3u);
  WeightsAssembler a(arch);
  EXPECT_EQ(a.Pending(), "");
  EXPECT_FALSE(a.Add(chunks[2], std::nullopt));
  EXPECT_EQ(a.Pending(), "v7: 1 of 3 chunks");  // what a waiting agent logs
  EXPECT_FALSE(a.Add(chunks[0], std::nullopt));
  EXPECT_FALSE(a.Add(chunks[0], std::nullopt));  // a repeat does not complete it
  EXPECT_EQ(a.Pending(), "v7: 2 of 3 chunks");
  const auto done = a.Add(chunks[1], std::nullopt);
  ASSERT_TRUE(done);
  EXPECT_EQ(a.Pending(), "");
  EXPECT_EQ(done->version, 7u);
  EXPECT_EQ(done->blob, blob);
  EXPECT_EQ(a.rejected(), 0u);
}

TEST(WeightsAssemblerTest, IgnoresTheVersionInUseAndTakesARestartedLearnersOlderOne) {
  std::string arch = "net/1";
  std::vector<uint8_t> blob = Blob(10);
  WeightsAssembler a(arch);
  EXPECT_FALSE(a.Add(Chunks(3, arch, blob)[0], 3));
  EXPECT_TRUE(a.Add(Chunks(2, arch, blob)[0], 3));  // resumed from a checkpoint at step 2
  EXPECT_TRUE(a.Add(Chunks(4, arch, blob)[0], 3));
  EXPECT_EQ(a.rejected(), 0u);
}

TEST(WeightsAssemblerTest, RejectsAnotherArchitectureAndInconsistentSizes) {
  std::string arch = "net/1", other = "net/2";
  std::vector<uint8_t> blob = Blob(100);
  WeightsAssembler a(arch);
  EXPECT_FALSE(a.Add(Chunks(1, other, blob)[0], std::nullopt));
  EXPECT_EQ(a.rejected(), 1u);
  EXPECT_NE(a.last_error().find("another network"), std::string::npos);
  auto m = Chunks(2, arch, blob)[0];
  m.total_size = 150;  // the chunk is shorter than its header says
  EXPECT_FALSE(a.Add(m, std::nullopt));
  m = Chunks(3, arch, blob)[0];
  m.chunk = 1;  // beyond num_chunks
  EXPECT_FALSE(a.Add(m, std::nullopt));
  m = Chunks(4, arch, blob)[0];
  m.num_chunks = 2;  // 100 bytes fit one chunk
  EXPECT_FALSE(a.Add(m, std::nullopt));
  EXPECT_EQ(a.rejected(), 4u);
  EXPECT_TRUE(a.Add(Chunks(5, arch, blob)[0], std::nullopt));  // still accepts good ones
}

}  // namespace
}  // namespace rdh::nodes
