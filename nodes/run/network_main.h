#pragma once
// The main of every process that runs networks: RunMain's exit-code contract
// (nodes/base/main_guard.h), the allocator set-up (policy/allocator.h) done once, and LibTorch's
// errors reported by their message without the C++ frames behind it.
#include <functional>

namespace rdh::nodes {

int RunNetworkMain(const std::function<int()>& body);

}  // namespace rdh::nodes
