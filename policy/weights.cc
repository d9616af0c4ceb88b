#include "policy/weights.h"

#include <torch/torch.h>

#include <cstring>
#include <map>

namespace rdh::policy {
namespace {

constexpr char kMagic[4] = {'R', 'D', 'H', 'W'};
constexpr uint32_t kFormat = 1;

uint64_t Fnv1a(std::span<const uint8_t> bytes) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;
  }
  return h;
}

class Writer {
 public:
  template <typename T>
  void Put(const T& v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
  }
  void PutBytes(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    out.insert(out.end(), p, p + n);
  }
  void PutString(const std::string& s) {
    Put(static_cast<uint32_t>(s.size()));
    PutBytes(s.data(), s.size());
  }
  std::vector<uint8_t> out;
};

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> in) : in_(in) {}
  template <typename T>
  T Get(const char* what) {
    T v;
    std::memcpy(&v, Take(sizeof(T), what), sizeof(T));
    return v;
  }
  const uint8_t* Take(size_t n, const char* what) {
    if (n > in_.size() - pos_) {
      throw WeightsError("weights blob truncated: " + std::string(what) + " needs " +
                         std::to_string(n) + " bytes at offset " + std::to_string(pos_) +
                         ", the blob has " + std::to_string(in_.size()));
    }
    const uint8_t* p = in_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::string GetString(const char* what) {
    const uint32_t n = Get<uint32_t>(what);
    const uint8_t* p = Take(n, what);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  size_t pos() const { return pos_; }

 private:
  std::span<const uint8_t> in_;
  size_t pos_ = 0;
};

std::map<std::string, torch::Tensor> Tensors(const torch::nn::Module& net) {
  std::map<std::string, torch::Tensor> all;
  for (const auto& p : net.named_parameters(true)) all.emplace(p.key(), p.value());
  for (const auto& b : net.named_buffers(true)) all.emplace(b.key(), b.value());
  return all;
}

// Whether `blob` ends before its own structure does (header, architecture, every tensor, the
// checksum): a cut-short blob, as opposed to one whose bytes changed.
bool EndsEarly(std::span<const uint8_t> blob) {
  try {
    Reader r(blob);
    r.Take(sizeof(kMagic), "magic");
    r.Get<uint32_t>("format");
    r.GetString("architecture");
    const uint32_t count = r.Get<uint32_t>("tensor count");
    for (uint32_t i = 0; i < count; ++i) {
      r.GetString("tensor name");
      const uint8_t dtype = r.Get<uint8_t>("dtype");
      const uint32_t ndim = r.Get<uint32_t>("ndim");
      if (dtype > 1 || ndim > 8) return false;
      uint64_t numel = 1;
      for (uint32_t d = 0; d < ndim; ++d) {
        const int64_t n = r.Get<int64_t>("shape");
        if (n < 0 || n > (int64_t{1} << 32)) return false;
        numel *= static_cast<uint64_t>(n);
      }
      if (numel > blob.size()) return true;
      r.Take(static_cast<size_t>(numel) * (dtype == 0 ? 4 : 8), "tensor data");
    }
    r.Take(sizeof(uint64_t), "checksum");
    return false;
  } catch (const WeightsError&) {
    return true;
  }
}

// Header and checksum; returns a reader positioned after the architecture text.
Reader Open(std::span<const uint8_t> blob, std::string* architecture) {
  if (blob.size() < sizeof(kMagic) + sizeof(uint64_t)) {
    throw WeightsError("weights blob truncated: " + std::to_string(blob.size()) +
                       " bytes is shorter than any blob");
  }
  if (std::memcmp(blob.data(), kMagic, sizeof(kMagic)) != 0) {
    throw WeightsError("not a weights blob: it does not start with \"RDHW\"");
  }
  const auto body = blob.first(blob.size() - sizeof(uint64_t));
  uint64_t stored;
  std::memcpy(&stored, blob.data() + body.size(), sizeof stored);
  if (stored != Fnv1a(body)) {
    if (EndsEarly(blob)) {
      throw WeightsError("weights blob truncated: " + std::to_string(blob.size()) +
                         " bytes end before the tensors it declares (cut short?)");
    }
    throw WeightsError("weights blob corrupted: checksum mismatch (" + std::to_string(blob.size()) +
                       " bytes)");
  }
  Reader r(body);
  r.Take(sizeof(kMagic), "magic");
  const uint32_t format = r.Get<uint32_t>("format");
  if (format != kFormat) {
    throw WeightsError("weights blob format " + std::to_string(format) + " is not supported (" +
                       std::to_string(kFormat) + " is)");
  }
  *architecture = r.GetString("architecture");
  return r;
}

}  // namespace

std::vector<uint8_t> SaveWeights(const torch::nn::Module& net, const std::string& architecture) {
  Writer w;
  w.PutBytes(kMagic, sizeof kMagic);
  w.Put(kFormat);
  w.PutString(architecture);
  const auto tensors = Tensors(net);
  w.Put(static_cast<uint32_t>(tensors.size()));
  for (const auto& [name, t] : tensors) {
    const torch::Tensor c = t.detach().contiguous().cpu();
    if (c.scalar_type() != torch::kFloat32 && c.scalar_type() != torch::kFloat64) {
      throw WeightsError("SaveWeights supports float32 and float64 tensors, '" + name + "' is " +
                         std::string(c.dtype().name()));
    }
    w.PutString(name);
    w.Put(static_cast<uint8_t>(c.scalar_type() == torch::kFloat32 ? 0 : 1));
    w.Put(static_cast<uint32_t>(c.dim()));
    for (int64_t s : c.sizes()) w.Put(s);
    w.PutBytes(c.data_ptr(), c.nbytes());
  }
  w.Put(Fnv1a(w.out));
  return std::move(w.out);
}

std::string BlobArchitecture(std::span<const uint8_t> blob) {
  std::string arch;
  Open(blob, &arch);
  return arch;
}

void LoadWeights(torch::nn::Module& net, const std::string& architecture,
                 std::span<const uint8_t> blob) {
  std::string arch;
  Reader r = Open(blob, &arch);
  if (arch != architecture) {
    throw WeightsError("weights blob is for another architecture: blob '" + arch + "', network '" +
                       architecture + "'");
  }
  auto targets = Tensors(net);
  const uint32_t count = r.Get<uint32_t>("tensor count");
  if (count != targets.size()) {
    throw WeightsError("weights blob has " + std::to_string(count) + " tensors, the network " +
                       std::to_string(targets.size()));
  }
  // Parse and check everything first; copy only when the whole blob is good.
  std::vector<std::pair<torch::Tensor, torch::Tensor>> staged;
  for (uint32_t i = 0; i < count; ++i) {
    const std::string name = r.GetString("tensor name");
    const auto it = targets.find(name);
    if (it == targets.end()) throw WeightsError("weights blob has unknown tensor '" + name + "'");
    const uint8_t dtype = r.Get<uint8_t>("dtype");
    if (dtype > 1) throw WeightsError("weights blob tensor '" + name + "' has unknown dtype");
    const uint32_t ndim = r.Get<uint32_t>("ndim");
    if (ndim > 8)
      throw WeightsError("weights blob tensor '" + name + "' has " + std::to_string(ndim) +
                         " dimensions");
    std::vector<int64_t> shape(ndim);
    int64_t numel = 1;
    for (auto& s : shape) {
      s = r.Get<int64_t>("shape");
      if (s < 0 || s > (int64_t{1} << 32))
        throw WeightsError("weights blob tensor '" + name + "' has a bad shape");
      numel *= s;
    }
    const torch::Tensor& target = it->second;
    if (target.sizes() != c10::IntArrayRef(shape)) {
      throw WeightsError("weights blob tensor '" + name + "' has shape " +
                         c10::str(c10::IntArrayRef(shape)) + ", the network " +
                         c10::str(target.sizes()));
    }
    const auto type = dtype == 0 ? torch::kFloat32 : torch::kFloat64;
    const size_t bytes = static_cast<size_t>(numel) * (dtype == 0 ? 4 : 8);
    const uint8_t* data = r.Take(bytes, "tensor data");
    torch::Tensor value = torch::empty(shape, torch::TensorOptions().dtype(type));
    std::memcpy(value.data_ptr(), data, bytes);
    if (!torch::isfinite(value).all().item<bool>()) {
      throw WeightsError("weights blob tensor '" + name + "' has non-finite values");
    }
    staged.emplace_back(target, value);
  }
  torch::NoGradGuard no_grad;
  for (auto& [target, value] : staged) target.copy_(value);
}

}  // namespace rdh::policy
