#include "nodes/base/stats.h"

#include <cmath>

namespace rdh::nodes {

MeanStd MeanAndStd(std::span<const double> v) {
  if (v.empty()) return {NAN, NAN};
  double sum = 0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double sq = 0;
  for (double x : v) sq += (x - mean) * (x - mean);
  return {mean, std::sqrt(sq / static_cast<double>(v.size()))};
}

}  // namespace rdh::nodes
