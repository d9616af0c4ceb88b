#pragma once
// What hz, bw and delay measure: the last N samples' source timestamps, serialized sizes and ages
// on arrival, and the lines `ros2 topic hz`, `bw` and `delay` print of them.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace rdh::nodes::inspect {

struct Arrival {
  double stamp;    // [s] the writer's clock, so a batch taken at once keeps its spacing
  uint32_t bytes;  // serialized size
  double delay;    // [s] taken at, on this host's clock, minus the stamp
};

enum class Measure { kRate, kBandwidth, kDelay };

class ArrivalWindow {
 public:
  explicit ArrivalWindow(size_t capacity) : capacity_(capacity) {}
  // Adds a sample, dropping the oldest-arrived one beyond the capacity.
  void Add(const Arrival& a);
  size_t size() const { return window_.size(); }
  // The two lines of `measure` over the window, in time order (several writers' samples may
  // interleave out of it); "" with fewer than 2 samples.
  std::string Text(Measure measure);

 private:
  size_t capacity_;
  std::deque<Arrival> window_;
  bool unsorted_ = false;
};

}  // namespace rdh::nodes::inspect
