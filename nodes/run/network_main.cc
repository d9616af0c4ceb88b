#include "nodes/run/network_main.h"

#include <c10/util/Exception.h>

#include <stdexcept>

#include "nodes/base/main_guard.h"
#include "policy/allocator.h"

namespace rdh::nodes {

int RunNetworkMain(const std::function<int()>& body) {
  return RunMain([&] {
    policy::KeepTensorMemoryInProcess();
    try {
      return body();
    } catch (const c10::Error& e) {
      throw std::runtime_error(e.what_without_backtrace());
    }
  });
}

}  // namespace rdh::nodes
