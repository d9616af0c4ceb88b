#pragma once
// Plain CDR (XCDR1, little-endian: the CDR_LE encapsulation that ROS 2 and Cyclone write) by
// hand, for the few messages the project reads or writes without a generated type: the world
// state the bridge turns into a scene, and the scene's visualization_msgs/msg/MarkerArray.
// Offsets and alignment count from the end of the 4-byte encapsulation header, as the standard
// says; a value of N bytes starts at a multiple of N (at most 8).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rdh::nodes::inspect {

class CdrWriter {
 public:
  CdrWriter() : bytes_{0x00, 0x01, 0x00, 0x00} {}  // CDR_LE, no options
  template <typename T>
  void Put(T v) {
    Align(sizeof(T));
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }
  void PutBool(bool v) { Put<uint8_t>(v ? 1 : 0); }
  void PutString(std::string_view s) {  // length with its NUL, the bytes, the NUL
    Put<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  void PutLength(size_t n) { Put<uint32_t>(static_cast<uint32_t>(n)); }  // of a sequence
  std::vector<uint8_t> Take() { return std::move(bytes_); }

 private:
  void Align(size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
  }
  std::vector<uint8_t> bytes_;
};

// Reads what CdrWriter writes; any read past the end, or a header other than CDR_LE, makes ok()
// false (and the values read 0), so a caller checks once at the end.
class CdrReader {
 public:
  explicit CdrReader(std::span<const uint8_t> bytes) : bytes_(bytes) {
    ok_ = bytes.size() >= 4 && bytes[0] == 0x00 && bytes[1] == 0x01;
  }
  template <typename T>
  T Get() {
    T v{};
    pos_ = Aligned(sizeof(T));
    if (!ok_ || pos_ + sizeof(T) > bytes_.size()) {
      ok_ = false;
      return v;
    }
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  bool GetBool() { return Get<uint8_t>() != 0; }
  std::string GetString() {
    const uint32_t n = Get<uint32_t>();
    if (!ok_ || n == 0 || pos_ + n > bytes_.size() || bytes_[pos_ + n - 1] != 0) {
      ok_ = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n - 1);
    pos_ += n;
    return s;
  }
  // A sequence's length, refused (ok() false) when even `min_element_bytes` each would not fit.
  uint32_t GetLength(size_t min_element_bytes) {
    const uint32_t n = Get<uint32_t>();
    if (ok_ && static_cast<uint64_t>(n) * min_element_bytes > bytes_.size() - pos_) ok_ = false;
    return ok_ ? n : 0;
  }
  bool ok() const { return ok_; }
  bool AtEnd() const { return pos_ == bytes_.size(); }

 private:
  size_t Aligned(size_t n) const {
    size_t p = pos_ < 4 ? 4 : pos_;
    while ((p - 4) % n != 0) ++p;
    return p;
  }
  std::span<const uint8_t> bytes_;
  size_t pos_ = 4;
  bool ok_ = false;
};

}  // namespace rdh::nodes::inspect
