#include "nodes/inspect/raw.h"

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <stdexcept>

namespace rdh::nodes::inspect {
namespace {

// A received sample: its bytes as they came off the wire. Keys are not read: every sample is of
// the one instance (hash 0, equal keys), which is all hz, bw and echo need.
struct RawSerdata : ddsi_serdata {
  std::vector<uint8_t> bytes;
};

// The application-side sample (dds_take on a raw reader): {size, malloc'd bytes}.
using RawSample = ddsi_sertype_cdr_data_t;

RawSerdata* NewSerdata(const ddsi_sertype* type, ddsi_serdata_kind kind) {
  auto* d = new RawSerdata();
  ddsi_serdata_init(d, type, kind);
  return d;
}

const RawSerdata* Raw(const ddsi_serdata* d) { return static_cast<const RawSerdata*>(d); }

// ---- serdata: bytes in, bytes out ----------------------------------------------------------

bool EqKey(const ddsi_serdata*, const ddsi_serdata*) { return true; }
uint32_t Size(const ddsi_serdata* d) { return static_cast<uint32_t>(Raw(d)->bytes.size()); }
void Free(ddsi_serdata* d) { delete static_cast<RawSerdata*>(d); }

ddsi_serdata* FromSer(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* fragchain,
                      size_t size) {
  RawSerdata* d = NewSerdata(type, kind);
  d->bytes.resize(size);
  // Fragments may overlap; each adds the bytes past what the previous ones covered.
  uint32_t off = 0;
  for (const nn_rdata* f = fragchain; f != nullptr; f = f->nextfrag) {
    if (f->maxp1 <= off) continue;
    if (f->min > off) break;  // a gap: never in a complete sample, and nothing to copy from
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(f->rmsg, NN_RDATA_PAYLOAD_OFF(f));
    const uint32_t end = std::min<uint32_t>(f->maxp1, static_cast<uint32_t>(size));
    if (end > off) std::memcpy(d->bytes.data() + off, payload + (off - f->min), end - off);
    off = f->maxp1;
  }
  return d;
}

ddsi_serdata* FromSerIov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                         const ddsrt_iovec_t* iov, size_t size) {
  RawSerdata* d = NewSerdata(type, kind);
  d->bytes.reserve(size);
  for (ddsrt_msg_iovlen_t i = 0; i < niov; ++i) {
    const auto* b = static_cast<const uint8_t*>(iov[i].iov_base);
    d->bytes.insert(d->bytes.end(), b, b + iov[i].iov_len);
  }
  d->bytes.resize(size);
  return d;
}

ddsi_serdata* FromKeyhash(const ddsi_sertype* type, const ddsi_keyhash*) {
  return NewSerdata(type, SDK_KEY);  // keys are not read: every keyhash is the one instance
}

ddsi_serdata* FromSample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  RawSerdata* d = NewSerdata(type, kind);
  if (kind == SDK_DATA) {
    const auto* s = static_cast<const RawSample*>(sample);
    d->bytes.assign(s->data, s->data + s->sz);
  }
  return d;
}

ddsi_serdata* ToUntyped(const ddsi_serdata* d) {
  RawSerdata* u = NewSerdata(d->type, SDK_KEY);
  u->type = nullptr;
  return u;
}

void ToSer(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, Raw(d)->bytes.data() + off, sz);
}

ddsi_serdata* ToSerRef(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = const_cast<uint8_t*>(Raw(d)->bytes.data() + off);
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void ToSerUnref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool ToSample(const ddsi_serdata* d, void* sample, void**, void*) {
  auto* s = static_cast<RawSample*>(sample);
  std::free(s->data);
  s->sz = 0;
  s->data = nullptr;
  if (d->kind != SDK_DATA) return true;
  const std::vector<uint8_t>& b = Raw(d)->bytes;
  s->data = static_cast<uint8_t*>(std::malloc(b.empty() ? 1 : b.size()));
  if (s->data == nullptr) return false;
  std::memcpy(s->data, b.data(), b.size());
  s->sz = static_cast<uint32_t>(b.size());
  return true;
}

bool UntypedToSample(const ddsi_sertype*, const ddsi_serdata*, void* sample, void**, void*) {
  auto* s = static_cast<RawSample*>(sample);  // a key-only sample: no key fields to fill
  std::free(s->data);
  s->sz = 0;
  s->data = nullptr;
  return true;
}

size_t Print(const ddsi_sertype*, const ddsi_serdata* d, char* buf, size_t size) {
  const int n = std::snprintf(buf, size, "(%zu bytes)", Raw(d)->bytes.size());
  return n < 0 || size == 0 ? 0 : std::min(static_cast<size_t>(n), size - 1);  // what was written
}

void GetKeyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) { std::memset(buf, 0, sizeof(*buf)); }

const ddsi_serdata_ops kSerdataOps = {
    EqKey,      Size,     FromSer,   FromSerIov,      FromKeyhash, FromSample, ToSer,      ToSerRef,
    ToSerUnref, ToSample, ToUntyped, UntypedToSample, Free,        Print,      GetKeyhash,
#ifdef DDS_HAS_SHM
    nullptr,    nullptr,  // no Iceoryx: the raw type has no fixed-size sample to place there
#endif
};

// ---- sertype: the samples are RawSample ------------------------------------------------------

void FreeType(ddsi_sertype* t) {
  ddsi_sertype_fini(t);
  delete t;
}

void ZeroSamples(const ddsi_sertype*, void* samples, size_t count) {
  std::memset(samples, 0, count * sizeof(RawSample));
}

void ReallocSamples(void** ptrs, const ddsi_sertype*, void* old, size_t oldcount, size_t count) {
  auto* s = static_cast<RawSample*>(std::realloc(old, count * sizeof(RawSample)));
  if (s != nullptr && count > oldcount)
    std::memset(s + oldcount, 0, (count - oldcount) * sizeof(RawSample));
  for (size_t i = 0; i < count; ++i) ptrs[i] = s != nullptr ? s + i : nullptr;
}

void FreeSamples(const ddsi_sertype*, void** ptrs, size_t count, dds_free_op_t op) {
  if (count == 0) return;
  auto* s = static_cast<RawSample*>(ptrs[0]);
  if (op & DDS_FREE_CONTENTS_BIT) {
    for (size_t i = 0; i < count; ++i) {
      std::free(s[i].data);
      s[i].data = nullptr;
      s[i].sz = 0;
    }
  }
  if (op & DDS_FREE_ALL_BIT) std::free(s);
}

bool EqualTypes(const ddsi_sertype*, const ddsi_sertype*) { return true; }  // name and ops match
uint32_t HashType(const ddsi_sertype*) { return 0; }

size_t SerializedSize(const ddsi_sertype*, const void* sample) {
  return static_cast<const RawSample*>(sample)->sz;
}

bool SerializeInto(const ddsi_sertype*, const void* sample, void* dst, size_t dst_size) {
  const auto* s = static_cast<const RawSample*>(sample);
  if (dst_size < s->sz) return false;
  std::memcpy(dst, s->data, s->sz);
  return true;
}

const ddsi_sertype_ops kSertypeOps = {
    ddsi_sertype_v0, nullptr,       FreeType,   ZeroSamples,
    ReallocSamples,  FreeSamples,   EqualTypes, HashType,
    nullptr,  // no type identifier: matched by type name
    nullptr,         nullptr,
    nullptr,  // one data representation: whatever arrives
    SerializedSize,  SerializeInto,
};

}  // namespace

dds_entity_t CreateRawWriter(dds::Participant& p, const std::string& topic,
                             const std::string& type_name, dds::Profile profile, int depth) {
  const dds_entity_t t = CreateRawTopic(p.handle(), topic, type_name, false);
  dds::Qos qos(profile, dds::Endpoint::kWriter, depth);
  qos.SetTypeHash(type_name.c_str());
  return dds::Check(dds_create_writer(p.handle(), t, qos.get(), nullptr), "writer on " + topic);
}

dds_entity_t CreateRawTopic(dds_entity_t participant, const std::string& name,
                            const std::string& type_name, bool keyed) {
  auto* type = new ddsi_sertype();
  ddsi_sertype_init_flags(type, type_name.c_str(), &kSertypeOps, &kSerdataOps,
                          keyed ? 0u : DDSI_SERTYPE_FLAG_TOPICKIND_NO_KEY);
  type->allowed_data_representation = DDS_DATA_REPRESENTATION_RESTRICT_DEFAULT;
  ddsi_sertype* used = type;
  const dds_entity_t topic =
      dds_create_topic_sertype(participant, name.c_str(), &used, nullptr, nullptr, nullptr);
  if (topic < 0) {
    ddsi_sertype_fini(type);  // not handed over on failure
    delete type;
    throw std::runtime_error("raw topic " + name + " (" + type_name +
                             "): " + dds_strretcode(topic));
  }
  return topic;
}

dds_return_t WriteRaw(dds_entity_t writer, std::span<const uint8_t> bytes) {
  RawSample s{static_cast<uint32_t>(bytes.size()), const_cast<uint8_t*>(bytes.data())};
  return dds_write(writer, &s);  // FromSample copies the bytes
}

std::vector<uint8_t> SerializedBytes(const ddsi_serdata* d) {
  std::vector<uint8_t> out(ddsi_serdata_size(d));
  if (!out.empty()) ddsi_serdata_to_ser(d, 0, out.size(), out.data());
  return out;
}

std::string EncapsulationName(const std::vector<uint8_t>& bytes) {
  if (bytes.size() < 4) return "?";
  static const char* const kNames[] = {"CDR_BE",    "CDR_LE",    "PL_CDR_BE",  "PL_CDR_LE",
                                       "?",         "?",         "CDR2_BE",    "CDR2_LE",
                                       "D_CDR2_BE", "D_CDR2_LE", "PL_CDR2_BE", "PL_CDR2_LE"};
  const unsigned id = (static_cast<unsigned>(bytes[0]) << 8) | bytes[1];
  return id < std::size(kNames) ? kNames[id] : "?";
}

std::string PrintRaw(const std::string& type_name, const std::vector<uint8_t>& bytes,
                     size_t max_bytes) {
  const size_t shown = max_bytes == 0 ? bytes.size() : std::min(bytes.size(), max_bytes);
  std::string out = "type: " + type_name + "\nsize: " + std::to_string(bytes.size()) +
                    "\nencapsulation: " + EncapsulationName(bytes) + "\ndata: |\n";
  char line[96];
  for (size_t row = 0; row < shown; row += 16) {
    int n = std::snprintf(line, sizeof(line), "  %04zx:", row);
    std::string ascii;
    for (size_t i = row; i < row + 16; ++i) {
      if (i < shown) {
        n += std::snprintf(line + n, sizeof(line) - n, " %02x", bytes[i]);
        ascii += (bytes[i] >= 0x20 && bytes[i] < 0x7f) ? static_cast<char>(bytes[i]) : '.';
      } else {
        n += std::snprintf(line + n, sizeof(line) - n, "   ");
      }
    }
    out += std::string(line) + "  |" + ascii + "|\n";
  }
  if (shown < bytes.size()) {
    out += "  ... " + std::to_string(bytes.size() - shown) + " more bytes (--full shows all)\n";
  }
  return out;
}

}  // namespace rdh::nodes::inspect
