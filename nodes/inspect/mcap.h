#pragma once
// MCAP files (mcap.dev): the format `ros2 bag record` writes by default and Foxglove and
// PlotJuggler open. rdh_topic bag record writes one per recording, with the ros2 profile: one
// channel per topic, its messages as received (CDR with its encapsulation header), and for the
// project's types the .msg definitions as ros2msg schemas, so a reader decodes them by name.
//
// The layout is the one indexed readers expect: schemas, channels and messages in chunks
// (compressed with zstd or lz4, or not), each followed by its message indexes; then a summary
// section (schemas, channels, statistics, chunk indexes, grouped and located by summary offset
// records) that a reader opens from the footer without reading the data; CRCs on every chunk,
// the data section and the summary. A chunk is written when it holds `chunk_size` bytes or has
// been open `chunk_seconds`, so a recording killed mid-way loses at most its open chunk, and
// what it wrote before is recovered (ReadMcap with recover).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "nodes/inspect/discovery.h"

namespace rdh::nodes::inspect {

enum class McapCompression { kNone, kZstd, kLz4 };
// "none", "zstd", "lz4" (throws InputError on anything else); the name a chunk record carries.
McapCompression ParseMcapCompression(const std::string& name);
std::string McapCompressionName(McapCompression c);  // "", "zstd", "lz4"

struct McapWriterOptions {
  McapCompression compression = McapCompression::kZstd;
  size_t chunk_size = 4 << 20;  // uncompressed bytes that close a chunk
  double chunk_seconds = 1.0;   // how long a chunk stays open at most (Tick)
};

class McapWriter {
 public:
  // Creates (or truncates) `file` and writes its header; throws naming the file if it cannot.
  explicit McapWriter(const std::filesystem::path& file, McapWriterOptions options = {});
  ~McapWriter();  // Close()
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // A channel for `topic` (a ROS 2 name, /world/state) of `type` (rdhnet_msgs/msg/WorldState)
  // with its ros2msg schema (empty: no definition, as for a foreign type, whose schema record
  // then only names the type) and its writers' QoS as rosbag2 records it (Rosbag2QosProfiles;
  // ros2 bag play replays a topic whose publishers were all transient-local as latched);
  // returns its id. Channels may be added at any time, before their first message.
  // `schema_encoding` empty: ros2msg when there is a schema.
  uint16_t AddChannel(const std::string& topic, const std::string& type, const std::string& schema,
                      const std::string& offered_qos_profiles,
                      const std::string& schema_encoding = "");
  // One message: times in ns since the Unix epoch (when it was received, when it was written).
  void Write(uint16_t channel, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
             std::span<const uint8_t> data);
  // Writes the open chunk if it has been open chunk_seconds (call it now and then).
  void Tick();
  // Ends the file: the last chunk, data end, summary, footer, magic. Idempotent.
  void Close();

  uint64_t messages() const { return messages_; }
  uint64_t bytes() const { return pos_; }  // written to the file so far

 private:
  void Put(std::span<const uint8_t> bytes);  // to the file, counted and CRC'd
  // One record into the file: opcode, length, then `content` and `tail` as one body.
  void Record(uint8_t opcode, std::span<const uint8_t> content, std::span<const uint8_t> tail = {});
  // One record into the open chunk.
  void ChunkRecord(uint8_t opcode, std::span<const uint8_t> content,
                   std::span<const uint8_t> tail = {});
  void WriteChunk();  // the open chunk and its message indexes, if it holds anything

  struct ChunkIndex {
    uint64_t start_time, end_time, offset, length, index_length, compressed, uncompressed;
    std::map<uint16_t, uint64_t> index_offsets;
  };
  std::filesystem::path file_;
  McapWriterOptions options_;
  std::ofstream out_;
  uint64_t pos_ = 0;
  uint32_t data_crc_ = 0, summary_crc_ = 0;
  bool in_summary_ = false;
  // The summary's copies: schema and channel record bodies, by id.
  std::map<uint16_t, std::vector<uint8_t>> schemas_, channels_;
  std::map<uint16_t, uint64_t> channel_counts_;
  std::vector<ChunkIndex> chunk_indexes_;
  uint64_t messages_ = 0, first_time_ = 0, last_time_ = 0;
  // The open chunk: its records, message offsets per channel, times.
  std::vector<uint8_t> chunk_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;
  uint64_t chunk_messages_ = 0, chunk_start_ = 0, chunk_end_ = 0;
  double chunk_opened_ = 0;  // [s, monotonic]
  bool closed_ = false;
};

// What an MCAP file holds (for `rdh_topic bag info` and the tests).
struct McapChannelInfo {
  uint16_t id = 0;
  std::string topic, type, schema_encoding, message_encoding, schema;
  std::string offered_qos_profiles;  // the channel's metadata entry (rosbag2's YAML), or empty
  uint64_t messages = 0, bytes = 0;  // bytes: 0 when read from the summary
};
struct McapInfo {
  std::string profile, library;
  std::vector<McapChannelInfo> channels;
  uint64_t messages = 0, first_log_time = 0, last_log_time = 0;
  uint64_t first_publish_time = 0;  // the earliest source timestamp (0 from the summary)
  uint64_t chunks = 0;
  std::vector<std::string> compressions;  // of the chunks, each named once ("" for none)
  bool from_summary = false;              // read from the summary section alone
};
// One message: its channel, its receive and source times [ns], and where its bytes are.
struct McapMessage {
  uint16_t channel = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0, publish_time = 0;
  uint32_t block = 0;           // 0: the file's bytes, k: the k-th decompressed chunk
  size_t offset = 0, size = 0;  // in that block
};
// A whole file, read once: what it holds and its messages in file order.
struct McapFile {
  McapInfo info;
  std::vector<McapMessage> messages;
  std::vector<uint8_t> bytes;                // the file as read
  std::vector<std::vector<uint8_t>> chunks;  // the compressed chunks' records, decompressed
  // Where the file is cut short (a recording killed, a disk full): the offset of the first
  // record that is not whole (0: the file is whole). Only with recover.
  uint64_t cut_at = 0;
  std::span<const uint8_t> Data(const McapMessage& m) const {
    const std::vector<uint8_t>& b = m.block == 0 ? bytes : chunks[m.block - 1];
    return {b.data() + m.offset, m.size};
  }
};
// Every record, in file order, chunks decompressed and CRCs checked. Throws InputError naming
// the file and the byte offset where it is not MCAP or is cut short; with `recover`, a file cut
// short instead gives every message of its whole records (and chunks), and says where it ends
// (cut_at).
McapFile ReadMcap(const std::filesystem::path& file, bool recover = false);
// The summary alone (header, footer, summary section: a few reads, whatever the file's size),
// with its CRC checked; nullopt when the file has none (unindexed, or cut short). Throws
// InputError naming the file when it is not MCAP or its summary is damaged.
std::optional<McapInfo> ReadMcapSummary(const std::filesystem::path& file);

// `offered` as the YAML list rosbag2 (Jazzy, metadata version 9) writes in a channel's
// offered_qos_profiles: policies by name, durations as sec/nsec (infinite: rmw's
// RMW_DURATION_INFINITE, 9223372036 s 854775807 ns).
std::string Rosbag2QosProfiles(std::span<const OfferedQos> offered);

}  // namespace rdh::nodes::inspect
