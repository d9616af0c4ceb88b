#pragma once
// The exit-code contract of every process main: 0 success, 2 a configuration mistake (message,
// no stack trace), 1 any other failure.
#include <functional>

namespace rdh::nodes {

int RunMain(const std::function<int()>& body);

}  // namespace rdh::nodes
