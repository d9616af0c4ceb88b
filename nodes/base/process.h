#pragma once
// What every long-running process shares, DDS or not: stop signals, the monotonic clock and the
// one-line log format.
#include <atomic>
#include <cstdio>
#include <string>

namespace rdh::nodes {

// SIGINT / SIGTERM set the flag the process loops poll (they wait in slices of <= 100 ms).
void InstallStopHandlers();
const std::atomic<bool>& StopRequested();

// [s] on the steady clock: every rate, timeout and wall time of the project reads this one.
double MonotonicSeconds();

// One line on stderr, "[node] message" (printf format).
template <typename... Args>
void NodeLog(const std::string& node, const char* fmt, Args... args) {
  std::fprintf(stderr, "[%s] ", node.c_str());
  std::fprintf(stderr, fmt, args...);
  std::fprintf(stderr, "\n");
}

}  // namespace rdh::nodes
