#include "nodes/inspect/mcap.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <iterator>
#include <map>
#include <set>

#include "nodes/base/crc32.h"
#include "nodes/base/input_error.h"
#include "nodes/base/process.h"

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
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
constexpr size_t kFooterAndMagic = 1 + 8 + 8 + 8 + 4 + sizeof(kMagic);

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
  Bytes& Raw(std::span<const uint8_t> r) {
    b.insert(b.end(), r.begin(), r.end());
    return *this;
  }
  // A map or array: its byte length, then its entries.
  Bytes& Sized(const Bytes& entries) {
    Int(static_cast<uint32_t>(entries.b.size()));
    return Raw(entries.b);
  }
};

std::vector<uint8_t> Compress(McapCompression c, std::span<const uint8_t> in) {
  std::vector<uint8_t> out;
  if (c == McapCompression::kZstd) {
    out.resize(ZSTD_compressBound(in.size()));
    const size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 1);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
  } else if (c == McapCompression::kLz4) {  // the LZ4 frame format, as MCAP's lz4 chunks are
    out.resize(LZ4F_compressFrameBound(in.size(), nullptr));
    const size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
    out.resize(n);
  } else {
    out.assign(in.begin(), in.end());
  }
  return out;
}

// The chunk's records back; empty optional with the reason in `why` when they do not decompress
// to `size` bytes.
std::optional<std::vector<uint8_t>> Decompress(const std::string& compression,
                                               std::span<const uint8_t> in, uint64_t size,
                                               std::string* why) {
  std::vector<uint8_t> out(size);
  if (compression == "zstd") {
    const size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
    if (ZSTD_isError(n) || n != size) {
      *why = ZSTD_isError(n) ? ZSTD_getErrorName(n) : "a size other than the chunk says";
      return std::nullopt;
    }
    return out;
  }
  if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      *why = "no lz4 context";
      return std::nullopt;
    }
    size_t at = 0, got = 0;
    size_t r = 1;
    while (r != 0 && at < in.size()) {
      size_t src = in.size() - at, dst = out.size() - got;
      r = LZ4F_decompress(ctx, out.data() + got, &dst, in.data() + at, &src, nullptr);
      if (LZ4F_isError(r)) break;
      at += src;
      got += dst;
      if (src == 0 && dst == 0) break;
    }
    LZ4F_freeDecompressionContext(ctx);
    if (LZ4F_isError(r) || got != size) {
      *why = LZ4F_isError(r) ? LZ4F_getErrorName(r) : "a size other than the chunk says";
      return std::nullopt;
    }
    return out;
  }
  *why = "compression '" + compression + "' is not zstd, lz4 or none";
  return std::nullopt;
}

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

McapCompression ParseMcapCompression(const std::string& name) {
  if (name == "none" || name.empty()) return McapCompression::kNone;
  if (name == "zstd") return McapCompression::kZstd;
  if (name == "lz4") return McapCompression::kLz4;
  throw InputError("compression '" + name + "': not one of none, zstd, lz4");
}

std::string McapCompressionName(McapCompression c) {
  return c == McapCompression::kZstd ? "zstd" : c == McapCompression::kLz4 ? "lz4" : "";
}

McapWriter::McapWriter(const std::filesystem::path& file, McapWriterOptions options)
    : file_(file), options_(options), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw InputError(file.string() + ": cannot create the recording");
  Put(kMagic);
  Record(kHeader, Bytes().Str("ros2").Str("rdhnet rdh_topic record").b);
  out_.flush();
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (...) {  // a destructor does not throw; Close() called explicitly reports
  }
}

void McapWriter::Put(std::span<const uint8_t> bytes) {
  out_.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
  pos_ += bytes.size();
  if (in_summary_) {
    summary_crc_ = Crc32(bytes.data(), bytes.size(), summary_crc_);
  } else {
    data_crc_ = Crc32(bytes.data(), bytes.size(), data_crc_);
  }
}

void McapWriter::Record(uint8_t opcode, std::span<const uint8_t> content,
                        std::span<const uint8_t> tail) {
  Bytes head;
  head.Int(opcode).Int(static_cast<uint64_t>(content.size() + tail.size()));
  Put(head.b);
  Put(content);
  Put(tail);
}

void McapWriter::ChunkRecord(uint8_t opcode, std::span<const uint8_t> content,
                             std::span<const uint8_t> tail) {
  if (chunk_.empty()) chunk_opened_ = MonotonicSeconds();
  Bytes head;
  head.Int(opcode).Int(static_cast<uint64_t>(content.size() + tail.size()));
  chunk_.insert(chunk_.end(), head.b.begin(), head.b.end());
  chunk_.insert(chunk_.end(), content.begin(), content.end());
  chunk_.insert(chunk_.end(), tail.begin(), tail.end());
}

uint16_t McapWriter::AddChannel(const std::string& topic, const std::string& type,
                                const std::string& schema, const std::string& offered_qos_profiles,
                                const std::string& schema_encoding) {
  // A schema record even without a definition: an empty encoding says there is none, and its
  // name keeps the type (which bag play needs).
  const auto schema_id = static_cast<uint16_t>(schemas_.size() + 1);
  Bytes s;
  std::string encoding = schema_encoding;
  if (encoding.empty() && !schema.empty()) encoding = "ros2msg";
  s.Int(schema_id).Str(type).Str(encoding).Str(schema);
  ChunkRecord(kSchema, s.b);
  schemas_[schema_id] = s.b;
  const auto id = static_cast<uint16_t>(channels_.size() + 1);
  // The ros2 profile asks for the offered QoS (empty lets a player use its defaults).
  Bytes c;
  c.Int(id).Int(schema_id).Str(topic).Str("cdr").Sized(
      Bytes().Str("offered_qos_profiles").Str(offered_qos_profiles));
  ChunkRecord(kChannel, c.b);
  channels_[id] = c.b;
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::Write(uint16_t channel, uint32_t sequence, uint64_t log_time,
                       uint64_t publish_time, std::span<const uint8_t> data) {
  if (!channels_.count(channel)) {
    throw std::logic_error(file_.string() + ": a message on channel " + std::to_string(channel) +
                           ", never added");
  }
  chunk_index_[channel].emplace_back(log_time, chunk_.size());
  Bytes m;  // the fields; the data follows them
  m.Int(channel).Int(sequence).Int(log_time).Int(publish_time);
  ChunkRecord(kMessage, m.b, data);
  chunk_start_ = chunk_messages_ ? std::min(chunk_start_, log_time) : log_time;
  chunk_end_ = std::max(chunk_end_, log_time);
  first_time_ = messages_ ? std::min(first_time_, log_time) : log_time;
  last_time_ = std::max(last_time_, log_time);
  ++chunk_messages_;
  ++messages_;
  ++channel_counts_[channel];
  if (chunk_.size() >= options_.chunk_size) WriteChunk();
}

void McapWriter::Tick() {
  if (chunk_messages_ > 0 && MonotonicSeconds() - chunk_opened_ >= options_.chunk_seconds) {
    WriteChunk();
  }
}

void McapWriter::WriteChunk() {
  if (chunk_.empty()) return;
  ChunkIndex index{};
  index.start_time = chunk_messages_ ? chunk_start_ : 0;
  index.end_time = chunk_messages_ ? chunk_end_ : 0;
  index.offset = pos_;
  index.uncompressed = chunk_.size();
  const std::vector<uint8_t> records = Compress(options_.compression, chunk_);
  index.compressed = records.size();
  Bytes head;
  head.Int(index.start_time).Int(index.end_time).Int(index.uncompressed);
  head.Int(Crc32(chunk_.data(), chunk_.size())).Str(McapCompressionName(options_.compression));
  head.Int(static_cast<uint64_t>(records.size()));
  Record(kChunk, head.b, records);
  index.length = pos_ - index.offset;
  for (const auto& [channel, entries] : chunk_index_) {
    index.index_offsets[channel] = pos_;
    Bytes e;
    for (const auto& [time, offset] : entries) e.Int(time).Int(offset);
    Record(kMessageIndex, Bytes().Int(channel).Sized(e).b);
  }
  index.index_length = pos_ - index.offset - index.length;
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
  chunk_messages_ = chunk_start_ = chunk_end_ = 0;
  out_.flush();  // what a kill would lose is the open chunk, no more
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
}

void McapWriter::Close() {
  if (closed_) return;
  closed_ = true;
  WriteChunk();
  Record(kDataEnd, Bytes().Int(data_crc_).b);
  // The summary: each kind of record in a group, and where each group is.
  const uint64_t summary_start = pos_;
  in_summary_ = true;
  struct Group {
    uint8_t opcode;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](uint8_t opcode, const auto& write) {
    const uint64_t start = pos_;
    write();
    if (pos_ > start) groups.push_back({opcode, start, pos_ - start});
  };
  group(kSchema, [&] {
    for (const auto& [id, body] : schemas_) Record(kSchema, body);
  });
  group(kChannel, [&] {
    for (const auto& [id, body] : channels_) Record(kChannel, body);
  });
  group(kStatistics, [&] {
    Bytes counts;
    for (const auto& [id, n] : channel_counts_) counts.Int(id).Int(n);
    Bytes st;
    st.Int(messages_).Int(static_cast<uint16_t>(schemas_.size()));
    st.Int(static_cast<uint32_t>(channels_.size())).Int(uint32_t{0}).Int(uint32_t{0});
    st.Int(static_cast<uint32_t>(chunk_indexes_.size()));
    st.Int(messages_ ? first_time_ : 0).Int(messages_ ? last_time_ : 0).Sized(counts);
    Record(kStatistics, st.b);
  });
  group(kChunkIndex, [&] {
    for (const ChunkIndex& c : chunk_indexes_) {
      Bytes offsets;
      for (const auto& [channel, offset] : c.index_offsets) offsets.Int(channel).Int(offset);
      Bytes ci;
      ci.Int(c.start_time).Int(c.end_time).Int(c.offset).Int(c.length).Sized(offsets);
      ci.Int(c.index_length).Str(McapCompressionName(options_.compression));
      ci.Int(c.compressed).Int(c.uncompressed);
      Record(kChunkIndex, ci.b);
    }
  });
  const uint64_t offsets_start = pos_;
  for (const Group& g : groups)
    Record(kSummaryOffset, Bytes().Int(g.opcode).Int(g.start).Int(g.length).b);
  // The footer's CRC covers the summary through the footer's own offsets.
  Bytes footer;
  footer.Int(uint8_t{kFooter}).Int(uint64_t{20}).Int(summary_start).Int(offsets_start);
  Put(footer.b);
  in_summary_ = false;
  Put(Bytes().Int(summary_crc_).b);
  Put(kMagic);
  out_.close();
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
}

namespace {

// The schema and channel records' fields, as both sections hold them.
struct SchemaRecord {
  std::string name, encoding, data;
};
void ParseSchema(Cursor& r, std::map<uint16_t, SchemaRecord>& schemas) {
  SchemaRecord& s = schemas[r.Int<uint16_t>()];
  s.name = r.Str();
  s.encoding = r.Str();
  s.data = r.Str();
}

McapChannelInfo ParseChannel(Cursor& r, const std::map<uint16_t, SchemaRecord>& schemas) {
  McapChannelInfo ch;
  ch.id = r.Int<uint16_t>();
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
  return ch;
}

void AddCompression(McapInfo& info, const std::string& c) {
  if (std::find(info.compressions.begin(), info.compressions.end(), c) == info.compressions.end())
    info.compressions.push_back(c);
}

}  // namespace

McapFile ReadMcap(const std::filesystem::path& file, bool recover) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open");
  McapFile out;
  out.bytes.resize(std::filesystem::file_size(file));  // in one read, not byte by byte
  in.read(reinterpret_cast<char*>(out.bytes.data()),
          static_cast<std::streamsize>(out.bytes.size()));
  if (!in) throw InputError(file.string() + ": cannot read it whole");
  const std::vector<uint8_t>& b = out.bytes;
  const auto magic_at = [&](size_t at) {
    return b.size() >= at + sizeof(kMagic) && std::memcmp(&b[at], kMagic, sizeof(kMagic)) == 0;
  };
  if (!magic_at(0)) throw InputError(file.string() + ": not an MCAP file (no magic at byte 0)");
  McapInfo& info = out.info;
  std::map<uint16_t, SchemaRecord> schemas;
  bool footer = false, data_end = false;
  // The records of `c` in order: up to the footer at the top level, to its end in a chunk
  // (`block`: 0 for the file, k for the k-th decompressed chunk).
  std::function<void(Cursor&, bool, uint32_t)> records;
  // One record at `r` (its body), of opcode `op`, starting at byte `start` of its block.
  const auto record = [&](uint8_t op, Cursor& r, size_t start, uint32_t block) {
    switch (op) {
      case kHeader:
        info.profile = r.Str();
        info.library = r.Str();
        break;
      case kSchema: {
        if (data_end) break;  // the summary's copy
        ParseSchema(r, schemas);
        break;
      }
      case kChannel: {
        if (data_end) break;  // the summary's copy
        McapChannelInfo ch = ParseChannel(r, schemas);
        // An older file of ours may repeat a channel: keep the first.
        if (std::none_of(info.channels.begin(), info.channels.end(),
                         [&](const McapChannelInfo& k) { return k.id == ch.id; })) {
          info.channels.push_back(ch);
        }
        break;
      }
      case kMessage: {
        const auto channel = r.Int<uint16_t>();
        const auto sequence = r.Int<uint32_t>();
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
        out.messages.push_back(
            {channel, sequence, log_time, publish_time, block, r.at, r.end - r.at});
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
        const auto size = r.Int<uint64_t>();
        const auto crc = r.Int<uint32_t>();
        const std::string compression = r.Str();
        const auto len = r.Int<uint64_t>();
        r.Need(len);
        const std::span<const uint8_t> stored(b.data() + r.at, len);
        const auto damaged = [&](const std::string& why) {
          return InputError(file.string() + ": the chunk at byte " + std::to_string(start) +
                            " is damaged: " + why);
        };
        ++info.chunks;
        AddCompression(info, compression);
        if (compression.empty()) {
          if (crc != 0 && Crc32(stored.data(), stored.size()) != crc) throw damaged("bad CRC");
          Cursor inner{b, r.at, r.at + len, file};
          records(inner, false, 0);
          break;
        }
        std::string why;
        std::optional<std::vector<uint8_t>> plain = Decompress(compression, stored, size, &why);
        if (!plain) throw damaged(compression + ": " + why);
        if (crc != 0 && Crc32(plain->data(), plain->size()) != crc) throw damaged("bad CRC");
        out.chunks.push_back(std::move(*plain));
        const auto k = static_cast<uint32_t>(out.chunks.size());
        Cursor inner{out.chunks.back(), 0, out.chunks.back().size(), file};
        records(inner, false, k);
        break;
      }
      case kDataEnd:
        data_end = true;
        break;
      case kFooter:
        footer = true;
        break;
      default:  // indexes, statistics, summary offsets: what a linear read does not need
        break;
    }
  };
  records = [&](Cursor& c, bool top, uint32_t block) {
    while (top ? !footer : c.at < c.end) {
      const size_t start = c.at;
      const auto op = c.Int<uint8_t>();
      const auto len = c.Int<uint64_t>();
      c.Need(len);
      Cursor r{c.b, c.at, c.at + len, file};
      c.at += len;
      record(op, r, start, block);
    }
  };
  Cursor c{b, sizeof(kMagic), b.size(), file};
  if (!recover) {
    records(c, true, 0);
    if (!magic_at(c.at)) {
      throw InputError(file.string() + ": not an MCAP file: no closing magic after the footer");
    }
    return out;
  }
  // Record by record, each whole one kept: a record cut short, or a chunk that does not read,
  // is where the file ends.
  while (!footer) {
    const size_t start = c.at;
    const size_t messages = out.messages.size(), chunks = out.chunks.size();
    std::optional<McapInfo> before;  // a chunk's messages count whole or not at all
    try {
      const auto op = c.Int<uint8_t>();
      const auto len = c.Int<uint64_t>();
      c.Need(len);
      Cursor r{b, c.at, c.at + len, file};
      c.at += len;
      if (op == kChunk) before = info;
      record(op, r, start, 0);
    } catch (const InputError&) {
      out.messages.resize(messages);
      out.chunks.resize(chunks);
      if (before) info = std::move(*before);
      out.cut_at = start;
      return out;
    }
  }
  if (!magic_at(c.at)) out.cut_at = c.at;
  return out;
}

std::optional<McapInfo> ReadMcapSummary(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open");
  const auto size = static_cast<uint64_t>(std::filesystem::file_size(file));
  const auto read = [&](uint64_t at, uint64_t n) {
    std::vector<uint8_t> v(n);
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n));
    if (!in)
      throw InputError(file.string() + ": cannot read " + std::to_string(n) + " bytes at " +
                       std::to_string(at));
    return v;
  };
  if (size < sizeof(kMagic))
    throw InputError(file.string() + ": not an MCAP file (no magic at byte 0)");
  const std::vector<uint8_t> first = read(0, std::min<uint64_t>(size, 4096));
  if (std::memcmp(first.data(), kMagic, sizeof(kMagic)) != 0)
    throw InputError(file.string() + ": not an MCAP file (no magic at byte 0)");
  if (size < sizeof(kMagic) + kFooterAndMagic) return std::nullopt;
  const std::vector<uint8_t> tail = read(size - kFooterAndMagic, kFooterAndMagic);
  if (tail[0] != kFooter ||
      std::memcmp(tail.data() + kFooterAndMagic - sizeof(kMagic), kMagic, sizeof(kMagic)) != 0) {
    return std::nullopt;  // no footer at the end: cut short, or still being written
  }
  Cursor f{tail, 9, tail.size(), file};
  const auto summary_start = f.Int<uint64_t>();
  f.Int<uint64_t>();  // summary offset start: the groups are read in one go
  const auto summary_crc = f.Int<uint32_t>();
  const uint64_t footer_at = size - kFooterAndMagic;
  if (summary_start == 0) return std::nullopt;
  if (summary_start > footer_at)
    throw InputError(file.string() + ": the footer's summary start " +
                     std::to_string(summary_start) + " is past the footer");
  const std::vector<uint8_t> summary = read(summary_start, footer_at - summary_start);
  if (summary_crc != 0) {
    uint32_t crc = Crc32(summary.data(), summary.size());
    crc = Crc32(tail.data(), 1 + 8 + 8 + 8, crc);
    if (crc != summary_crc)
      throw InputError(file.string() + ": the summary section is damaged (bad CRC)");
  }
  McapInfo info;
  info.from_summary = true;
  {
    Cursor h{first, sizeof(kMagic), first.size(), file};
    if (h.Int<uint8_t>() == kHeader) {
      h.Int<uint64_t>();
      info.profile = h.Str();
      info.library = h.Str();
    }
  }
  std::map<uint16_t, SchemaRecord> schemas;
  std::map<uint16_t, uint64_t> counts;
  Cursor c{summary, 0, summary.size(), file};
  while (c.at < c.end) {
    const auto op = c.Int<uint8_t>();
    const auto len = c.Int<uint64_t>();
    c.Need(len);
    Cursor r{summary, c.at, c.at + len, file};
    c.at += len;
    switch (op) {
      case kSchema: {
        ParseSchema(r, schemas);
        break;
      }
      case kChannel:
        info.channels.push_back(ParseChannel(r, schemas));
        break;
      case kStatistics: {
        info.messages = r.Int<uint64_t>();
        r.Int<uint16_t>();
        r.Int<uint32_t>();
        r.Int<uint32_t>();
        r.Int<uint32_t>();
        info.chunks = r.Int<uint32_t>();
        info.first_log_time = r.Int<uint64_t>();
        info.last_log_time = r.Int<uint64_t>();
        const auto end = r.at + r.Int<uint32_t>();
        while (r.at < end) {
          const auto id = r.Int<uint16_t>();
          counts[id] = r.Int<uint64_t>();
        }
        break;
      }
      case kChunkIndex: {
        r.Int<uint64_t>();
        r.Int<uint64_t>();
        r.Int<uint64_t>();
        r.Int<uint64_t>();
        r.at += r.Int<uint32_t>();
        r.Int<uint64_t>();
        AddCompression(info, r.Str());
        break;
      }
      default:
        break;
    }
  }
  for (McapChannelInfo& ch : info.channels) ch.messages = counts[ch.id];
  return info;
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
