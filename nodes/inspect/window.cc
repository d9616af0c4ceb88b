#include "nodes/inspect/window.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "nodes/base/stats.h"

namespace rdh::nodes::inspect {

void ArrivalWindow::Add(const Arrival& a) {
  unsorted_ = unsorted_ || (!window_.empty() && a.stamp < window_.back().stamp);
  window_.push_back(a);
  if (window_.size() > capacity_) window_.pop_front();
}

std::string ArrivalWindow::Text(Measure measure) {
  if (window_.size() < 2) return "";
  if (unsorted_) {
    std::sort(window_.begin(), window_.end(),
              [](const Arrival& a, const Arrival& b) { return a.stamp < b.stamp; });
    unsorted_ = false;
  }
  const double span = window_.back().stamp - window_.front().stamp;
  char out[256];
  if (measure == Measure::kRate) {
    std::vector<double> periods;
    for (size_t i = 1; i < window_.size(); ++i)
      periods.push_back(window_[i].stamp - window_[i - 1].stamp);
    const double k = static_cast<double>(periods.size());
    std::snprintf(
        out, sizeof out, "average rate: %.3f\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n",
        span > 0 ? k / span : 0.0, *std::min_element(periods.begin(), periods.end()),
        *std::max_element(periods.begin(), periods.end()), MeanAndStd(periods).std, window_.size());
  } else if (measure == Measure::kDelay) {
    std::vector<double> delays;
    for (const Arrival& a : window_) delays.push_back(a.delay);
    const MeanStd m = MeanAndStd(delays);
    std::snprintf(out, sizeof out,
                  "average delay: %.6f\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n",
                  m.mean, *std::min_element(delays.begin(), delays.end()),
                  *std::max_element(delays.begin(), delays.end()), m.std, window_.size());
  } else {
    double bytes = 0;
    uint32_t mn = UINT32_MAX, mx = 0;
    for (const Arrival& a : window_) {
      bytes += a.bytes;
      mn = std::min(mn, a.bytes);
      mx = std::max(mx, a.bytes);
    }
    std::snprintf(
        out, sizeof out,
        "%.2f KB/s from %zu messages\n\tMessage size mean: %.2f KB min: %.2f KB max: %.2f KB\n",
        span > 0 ? bytes / span / 1000.0 : 0.0, window_.size(), bytes / window_.size() / 1000.0,
        mn / 1000.0, mx / 1000.0);
  }
  return out;
}

}  // namespace rdh::nodes::inspect
