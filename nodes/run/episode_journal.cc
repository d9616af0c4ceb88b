#include "nodes/run/episode_journal.h"

#include <fcntl.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "nodes/base/crc32.h"
#include "nodes/base/input_error.h"

namespace rdh::nodes {
namespace {

constexpr char kMagic[8] = {'R', 'D', 'H', 'J', 'R', 'N', 'L', '\n'};
constexpr uint32_t kFormat = 1;
constexpr size_t kHeaderBytes = 8 + 4 + 6 * 4 + 8 + 4;  // magic, format, spec, base, CRC
constexpr size_t kRecordOverhead = 4 + 4 + 4;           // kind, size, CRC
constexpr size_t kRowPayload = 5 * 8;

template <typename T>
void Put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <typename T>
T Get(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

std::string Error(const std::filesystem::path& path, const std::string& why) {
  return path.string() + ": " + why;
}

// The header's six shape fields.
std::array<int32_t, 6> Shape(const learner::EpisodeSpec& s) {
  return {s.num_agents, s.episode_limit, s.state_dim, s.num_entities, s.flat_dim, s.action_dim};
}

// Bytes of one episode's fields (batch size 1), in EpisodeBatch::Fields order.
size_t EpisodeBytes(const learner::EpisodeSpec& spec) {
  learner::EpisodeBatch zero = learner::EpisodeBatch::Zeros(spec, 1);
  size_t n = 0;
  for (torch::Tensor* t : zero.Fields()) n += t->numel() * t->element_size();
  return n;
}

void Seal(std::string& record) {
  const uint32_t crc = Crc32(record.data(), record.size());
  Put(record, crc);
}

}  // namespace

EpisodeJournal::EpisodeJournal(std::filesystem::path path, const learner::EpisodeSpec& spec,
                               int64_t base_index)
    : path_(std::move(path)), spec_(spec) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw RunFolderError(Error(path_, std::string("cannot open: ") + strerror(errno)));
  const off_t end = ::lseek(fd_, 0, SEEK_END);
  bytes_ = end < 0 ? 0 : end;
  if (bytes_ < static_cast<int64_t>(kHeaderBytes)) Reset(base_index);
}

EpisodeJournal::~EpisodeJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void EpisodeJournal::WriteHeader(int64_t base_index) {
  std::string h(kMagic, sizeof kMagic);
  Put(h, kFormat);
  for (int32_t v : Shape(spec_)) Put(h, v);
  Put(h, base_index);
  Seal(h);
  Write(h);
}

void EpisodeJournal::Write(const std::string& bytes) {
  // One write(2) per record: a process killed mid-way leaves it whole or cut short, never
  // interleaved. A short write (a full disk) is an error: the run cannot keep its promise.
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw RunFolderError(Error(path_, std::string("cannot write: ") + strerror(errno)));
    }
    done += static_cast<size_t>(n);
  }
  bytes_ += static_cast<int64_t>(bytes.size());
}

void EpisodeJournal::Reset(int64_t base_index) {
  if (::ftruncate(fd_, 0) != 0) {
    throw RunFolderError(Error(path_, std::string("cannot truncate: ") + strerror(errno)));
  }
  bytes_ = 0;
  WriteHeader(base_index);
}

void EpisodeJournal::AppendEpisode(int64_t index, const learner::EpisodeBatch& episode,
                                   int64_t source_id, double train_return) {
  std::string r;
  r.reserve(kRecordOverhead + 24 + EpisodeBytes(spec_));
  Put(r, static_cast<uint32_t>(JournalRecord::Kind::kEpisode));
  Put(r, uint32_t{0});  // the payload size, below
  Put(r, index);
  Put(r, source_id);
  Put(r, train_return);
  learner::EpisodeBatch e = episode;
  for (torch::Tensor* t : e.Fields()) {
    const torch::Tensor c = t->narrow(0, 0, 1).contiguous();
    r.append(static_cast<const char*>(c.data_ptr()), c.numel() * c.element_size());
  }
  const uint32_t payload = static_cast<uint32_t>(r.size() - 8);
  std::memcpy(r.data() + 4, &payload, 4);
  Seal(r);
  Write(r);
}

void EpisodeJournal::AppendRow(int64_t index, int64_t env_steps, int64_t episodes, double test_mean,
                               double test_std) {
  std::string r;
  Put(r, static_cast<uint32_t>(JournalRecord::Kind::kRow));
  Put(r, static_cast<uint32_t>(kRowPayload));
  Put(r, index);
  Put(r, env_steps);
  Put(r, episodes);
  Put(r, test_mean);
  Put(r, test_std);
  Seal(r);
  Write(r);
}

JournalContents EpisodeJournal::Read(const std::filesystem::path& path,
                                     const learner::EpisodeSpec& spec, bool repair) {
  JournalContents out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;  // no journal: nothing accepted since the checkpoint
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes) {  // killed while emptying it: nothing in it
    out.discarded_bytes = static_cast<int64_t>(bytes.size());
    return out;
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw RunFolderError(
        Error(path, "is not an episode journal (its first bytes are not RDHJRNL)"));
  }
  const char* h = bytes.data();
  if (Crc32(h, kHeaderBytes - 4) != Get<uint32_t>(h + kHeaderBytes - 4)) {
    throw RunFolderError(Error(path, "damaged header (CRC mismatch)"));
  }
  const uint32_t format = Get<uint32_t>(h + 8);
  if (format != kFormat) {
    throw RunFolderError(Error(path, "journal format " + std::to_string(format) +
                                         ", this build reads " + std::to_string(kFormat)));
  }
  const std::array<int32_t, 6> want = Shape(spec);
  for (int i = 0; i < 6; ++i) {
    if (Get<int32_t>(h + 12 + 4 * i) != want[i]) {
      throw RunFolderError(Error(path, "written for another task: episode shape field " +
                                           std::to_string(i) + " is " +
                                           std::to_string(Get<int32_t>(h + 12 + 4 * i)) +
                                           ", this run's " + std::to_string(want[i])));
    }
  }
  out.base_index = Get<int64_t>(h + 36);

  const size_t episode_payload = 24 + EpisodeBytes(spec);
  size_t at = kHeaderBytes;
  while (at + kRecordOverhead <= bytes.size()) {
    const char* p = bytes.data() + at;
    const auto kind = static_cast<JournalRecord::Kind>(Get<uint32_t>(p));
    const uint32_t size = Get<uint32_t>(p + 4);
    const bool known = (kind == JournalRecord::Kind::kEpisode && size == episode_payload) ||
                       (kind == JournalRecord::Kind::kRow && size == kRowPayload);
    if (!known || at + kRecordOverhead + size > bytes.size()) break;
    if (Crc32(p, 8 + size) != Get<uint32_t>(p + 8 + size)) break;
    const char* q = p + 8;
    JournalRecord r;
    r.kind = kind;
    r.index = Get<int64_t>(q);
    if (kind == JournalRecord::Kind::kEpisode) {
      r.source_id = Get<int64_t>(q + 8);
      r.train_return = Get<double>(q + 16);
      r.episode = learner::EpisodeBatch::Zeros(spec, 1);
      size_t off = 24;
      for (torch::Tensor* t : r.episode.Fields()) {
        const size_t n = t->numel() * t->element_size();
        std::memcpy(t->data_ptr(), q + off, n);
        off += n;
      }
    } else {
      r.env_steps = Get<int64_t>(q + 8);
      r.episodes = Get<int64_t>(q + 16);
      r.test_mean = Get<double>(q + 24);
      r.test_std = Get<double>(q + 32);
    }
    out.records.push_back(std::move(r));
    at += kRecordOverhead + size;
  }
  out.discarded_bytes = static_cast<int64_t>(bytes.size() - at);
  if (repair && out.discarded_bytes > 0) {
    std::error_code ec;
    std::filesystem::resize_file(path, at, ec);
    if (ec) throw RunFolderError(Error(path, "cannot cut off its damaged tail: " + ec.message()));
  }
  return out;
}

}  // namespace rdh::nodes
