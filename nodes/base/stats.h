#pragma once
// The one mean and standard deviation of the project: log.csv's test return over episodes, the
// report's mean over seeds, rdh_topic hz's period jitter.
#include <span>
#include <vector>

namespace rdh::nodes {

struct MeanStd {
  double mean, std;
};

// Mean and population standard deviation (divisor n, numpy's np.std, as the authors' logs and
// tables use); {NaN, NaN} for no values, std 0 for one. Two passes, so no cancellation.
MeanStd MeanAndStd(std::span<const double> values);

}  // namespace rdh::nodes
