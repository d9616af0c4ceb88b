#include "nodes/inspect/mcap.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <iterator>
#include <map>

#include "nodes/base/input_error.h"

namespace rdh::nodes::inspect {
namespace {

constexpr uint8_t kMagic[] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kDataEnd = 0x0F,
};

// Little-endian fields and uint32-length-prefixed strings, as the format serializes them.
struct Bytes {
  std::vector<uint8_t> b;
  template <typename T>
  Bytes& Int(T v) {
    for (size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
    return *this;
  }
  Bytes& Str(const std::string& s) {
    Int(static_cast<uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
    return *this;
  }
};

// A cursor over a file's bytes that fails with the file and offset when they run out.
struct Cursor {
  const std::vector<uint8_t>& b;
  size_t at, end;
  const std::filesystem::path& file;
  void Need(size_t n) const {
    if (n > end - at) {
      throw InputError(file.string() + ": not an MCAP file: cut short at byte " +
                       std::to_string(at));
    }
  }
  template <typename T>
  T Int() {
    Need(sizeof(T));
    T v = 0;
    for (size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<T>(static_cast<T>(b[at + i]) << (8 * i));
    at += sizeof(T);
    return v;
  }
  std::string Str() {
    const uint32_t n = Int<uint32_t>();
    Need(n);
    std::string s(b.begin() + at, b.begin() + at + n);
    at += n;
    return s;
  }
};

}  // namespace

McapWriter::McapWriter(const std::filesystem::path& file)
    : file_(file), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw InputError(file.string() + ": cannot create the recording");
  out_.write(reinterpret_cast<const char*>(kMagic), sizeof(kMagic));
  Record(kHeader, Bytes().Str("ros2").Str("rdhnet rdh_topic record").b);
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (...) {  // a destructor does not throw; Close() called explicitly reports
  }
}

void McapWriter::Record(uint8_t opcode, std::span<const uint8_t> content,
                        std::span<const uint8_t> tail) {
  Bytes head;
  head.Int(opcode).Int(static_cast<uint64_t>(content.size() + tail.size()));
  for (const std::span<const uint8_t> part : {std::span<const uint8_t>(head.b), content, tail}) {
    out_.write(reinterpret_cast<const char*>(part.data()),
               static_cast<std::streamsize>(part.size()));
  }
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
}

uint16_t McapWriter::AddChannel(const std::string& topic, const std::string& type,
                                const std::string& schema,
                                const std::string& offered_qos_profiles) {
  // A schema record even without a definition: an empty encoding says there is none, and its
  // name keeps the type (which bag play needs).
  const uint16_t schema_id = ++schemas_;
  Bytes s;
  s.Int(schema_id).Str(type).Str(schema.empty() ? "" : "ros2msg").Str(schema);
  Record(kSchema, s.b);
  const uint16_t id = ++channels_;
  Bytes c;
  // The ros2 profile asks for the offered QoS (empty lets a player use its defaults).
  Bytes metadata;
  metadata.Str("offered_qos_profiles").Str(offered_qos_profiles);
  c.Int(id).Int(schema_id).Str(topic).Str("cdr").Int(static_cast<uint32_t>(metadata.b.size()));
  c.b.insert(c.b.end(), metadata.b.begin(), metadata.b.end());
  Record(kChannel, c.b);
  return id;
}

void McapWriter::Write(uint16_t channel, uint32_t sequence, uint64_t log_time,
                       uint64_t publish_time, std::span<const uint8_t> data) {
  Bytes m;  // the fields; the data follows them as it is, not copied
  m.Int(channel).Int(sequence).Int(log_time).Int(publish_time);
  Record(kMessage, m.b, data);
}

void McapWriter::Close() {
  if (closed_) return;
  closed_ = true;
  Record(kDataEnd, Bytes().Int(uint32_t{0}).b);
  Record(kFooter, Bytes().Int(uint64_t{0}).Int(uint64_t{0}).Int(uint32_t{0}).b);
  out_.write(reinterpret_cast<const char*>(kMagic), sizeof(kMagic));
  out_.close();
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
}

McapFile ReadMcap(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open");
  McapFile out;
  out.bytes.assign(std::istreambuf_iterator<char>(in), {});
  const std::vector<uint8_t>& b = out.bytes;
  const auto magic_at = [&](size_t at) {
    return b.size() >= at + sizeof(kMagic) && std::memcmp(&b[at], kMagic, sizeof(kMagic)) == 0;
  };
  if (!magic_at(0)) throw InputError(file.string() + ": not an MCAP file (no magic at byte 0)");
  McapInfo& info = out.info;
  struct Schema {
    std::string name, encoding, data;
  };
  std::map<uint16_t, Schema> schemas;
  bool footer = false;
  // The records of `c` in order: up to the footer at the top level (`to_footer`), to its end
  // in a chunk.
  std::function<void(Cursor&, bool)> records;
  // One record at `r` (its body), of opcode `op`, starting at byte `start`; a chunk's records
  // are read in place (uncompressed chunks only).
  const auto record = [&](uint8_t op, Cursor& r, size_t start) {
    switch (op) {
      case kHeader:
        info.profile = r.Str();
        info.library = r.Str();
        break;
      case kSchema: {
        Schema& s = schemas[r.Int<uint16_t>()];
        s.name = r.Str();
        s.encoding = r.Str();
        s.data = r.Str();
        break;
      }
      case kChannel: {
        McapChannelInfo ch;
        ch.id = r.Int<uint16_t>();
        // A summary section repeats the channels of the data section: keep the first.
        if (std::any_of(info.channels.begin(), info.channels.end(),
                        [&](const McapChannelInfo& k) { return k.id == ch.id; })) {
          break;
        }
        const auto schema_id = r.Int<uint16_t>();
        ch.topic = r.Str();
        ch.message_encoding = r.Str();
        // map<string, string>: its byte length, then key and value strings.
        const auto map_end = r.at + r.Int<uint32_t>();
        while (r.at < map_end) {
          const std::string key = r.Str();
          const std::string value = r.Str();
          if (key == "offered_qos_profiles") ch.offered_qos_profiles = value;
        }
        if (const auto s = schemas.find(schema_id); s != schemas.end()) {
          ch.type = s->second.name;
          ch.schema_encoding = s->second.encoding;
          ch.schema = s->second.data;
        }
        info.channels.push_back(ch);
        break;
      }
      case kMessage: {
        const auto channel = r.Int<uint16_t>();
        r.Int<uint32_t>();  // sequence
        const auto log_time = r.Int<uint64_t>();
        const auto publish_time = r.Int<uint64_t>();
        const auto it = std::find_if(info.channels.begin(), info.channels.end(),
                                     [&](const McapChannelInfo& ch) { return ch.id == channel; });
        if (it == info.channels.end()) {
          throw InputError(file.string() + ": message at byte " + std::to_string(start) +
                           " is on channel " + std::to_string(channel) + ", never declared");
        }
        ++it->messages;
        it->bytes += r.end - r.at;
        out.messages.push_back({channel, log_time, publish_time, r.at, r.end - r.at});
        info.first_log_time = info.messages ? std::min(info.first_log_time, log_time) : log_time;
        info.first_publish_time =
            info.messages ? std::min(info.first_publish_time, publish_time) : publish_time;
        info.last_log_time = std::max(info.last_log_time, log_time);
        ++info.messages;
        break;
      }
      case kChunk: {  // start and end times, uncompressed size and CRC, compression, records
        r.Int<uint64_t>();
        r.Int<uint64_t>();
        r.Int<uint64_t>();
        r.Int<uint32_t>();
        const std::string compression = r.Str();
        const auto len = r.Int<uint64_t>();
        r.Need(len);
        if (!compression.empty()) {
          throw InputError(file.string() + ": the chunk at byte " + std::to_string(start) +
                           " is compressed (" + compression +
                           "), which this reader does not read yet");
        }
        Cursor in{b, r.at, r.at + len, file};
        records(in, false);
        break;
      }
      case kFooter:
        footer = true;
        break;
      default:  // records this reader does not need (data end, indexes, statistics, ...)
        break;
    }
  };
  records = [&](Cursor& c, bool to_footer) {
    while (to_footer ? !footer : c.at < c.end) {
      const size_t start = c.at;
      const auto op = c.Int<uint8_t>();
      const auto len = c.Int<uint64_t>();
      c.Need(len);
      Cursor r{b, c.at, c.at + len, file};
      c.at += len;
      record(op, r, start);
    }
  };
  Cursor c{b, sizeof(kMagic), b.size(), file};
  records(c, true);
  if (!magic_at(c.at)) {
    throw InputError(file.string() + ": not an MCAP file: no closing magic after the footer");
  }
  return out;
}

std::string Rosbag2QosProfiles(std::span<const OfferedQos> offered) {
  const auto duration = [](const char* key, int64_t ns) {
    const bool infinite = ns == OfferedQos::kInfinite;
    return std::string("  ") + key +
           ":\n    sec: " + std::to_string(infinite ? int64_t{9223372036} : ns / 1000000000) +
           "\n    nsec: " + std::to_string(infinite ? int64_t{854775807} : ns % 1000000000) + "\n";
  };
  std::string out;
  for (const OfferedQos& q : offered) {
    out += std::string("- history: ") + (q.keep_all ? "keep_all" : "keep_last") + "\n";
    out += "  depth: " + std::to_string(q.keep_all ? 0 : q.depth) + "\n";
    out += std::string("  reliability: ") + (q.reliable ? "reliable" : "best_effort") + "\n";
    out +=
        std::string("  durability: ") + (q.transient_local ? "transient_local" : "volatile") + "\n";
    out += duration("deadline", q.deadline) + duration("lifespan", q.lifespan);
    out += std::string("  liveliness: ") + (q.manual_liveliness ? "manual_by_topic" : "automatic") +
           "\n";
    out += duration("liveliness_lease_duration", q.lease);
    out += "  avoid_ros_namespace_conventions: false\n";
  }
  return out;
}

}  // namespace rdh::nodes::inspect
