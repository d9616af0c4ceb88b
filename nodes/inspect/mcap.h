#pragma once
// MCAP files (mcap.dev): the format `ros2 bag record` writes by default and Foxglove and
// PlotJuggler open. rdh_topic record writes one per recording, with the ros2 profile: one
// channel per topic, its messages as received (CDR with its encapsulation header), and for the
// project's types the .msg definitions as ros2msg schemas, so a reader decodes them by name.
// Unchunked and unindexed (both optional in the format); no CRCs (0: not computed).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "nodes/inspect/discovery.h"

namespace rdh::nodes::inspect {

class McapWriter {
 public:
  // Creates (or truncates) `file` and writes its header; throws naming the file if it cannot.
  explicit McapWriter(const std::filesystem::path& file);
  ~McapWriter();  // Close()
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // A channel for `topic` (a ROS 2 name, /world/state) of `type` (rdhnet_msgs/msg/WorldState)
  // with its ros2msg schema (empty: no definition, as for a foreign type, whose schema record
  // then only names the type) and its writers' QoS as rosbag2 records it (Rosbag2QosProfiles;
  // ros2 bag play replays a topic whose publishers were all transient-local as latched);
  // returns its id.
  uint16_t AddChannel(const std::string& topic, const std::string& type, const std::string& schema,
                      const std::string& offered_qos_profiles);
  // One message: times in ns since the Unix epoch (when it was received, when it was written).
  void Write(uint16_t channel, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
             std::span<const uint8_t> data);
  // Ends the file (data end, footer, magic). Idempotent.
  void Close();

 private:
  // One record: opcode, length, then `content` and `tail` as one body.
  void Record(uint8_t opcode, std::span<const uint8_t> content, std::span<const uint8_t> tail = {});

  std::filesystem::path file_;
  std::ofstream out_;
  uint16_t schemas_ = 0, channels_ = 0;
  bool closed_ = false;
};

// What an MCAP file holds (for `rdh_topic bag info` and the tests), read record by record.
struct McapChannelInfo {
  uint16_t id = 0;
  std::string topic, type, schema_encoding, message_encoding, schema;
  std::string offered_qos_profiles;  // the channel's metadata entry (rosbag2's YAML), or empty
  uint64_t messages = 0, bytes = 0;
};
struct McapInfo {
  std::string profile, library;
  std::vector<McapChannelInfo> channels;
  uint64_t messages = 0, first_log_time = 0, last_log_time = 0;
  uint64_t first_publish_time = 0;  // the earliest source timestamp
};
// One message: its channel, its receive and source times [ns], and where its bytes are.
struct McapMessage {
  uint16_t channel = 0;
  uint64_t log_time = 0, publish_time = 0;
  size_t offset = 0, size = 0;  // in McapFile::bytes
};
// A whole file, read once: what it holds and its messages in file order.
struct McapFile {
  McapInfo info;
  std::vector<McapMessage> messages;
  std::vector<uint8_t> bytes;  // the file as read
  std::span<const uint8_t> Data(const McapMessage& m) const {
    return {bytes.data() + m.offset, m.size};
  }
};
// Throws InputError naming the file and the byte offset where it is not MCAP or is cut short.
McapFile ReadMcap(const std::filesystem::path& file);

// `offered` as the YAML list rosbag2 (Jazzy, metadata version 9) writes in a channel's
// offered_qos_profiles: policies by name, durations as sec/nsec (infinite: rmw's
// RMW_DURATION_INFINITE, 9223372036 s 854775807 ns).
std::string Rosbag2QosProfiles(std::span<const OfferedQos> offered);

}  // namespace rdh::nodes::inspect
