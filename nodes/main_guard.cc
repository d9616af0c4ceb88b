#include "nodes/main_guard.h"

#include <cstdio>
#include <exception>

#include "nodes/yaml_section.h"

namespace rdh::nodes {

int RunMain(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "config error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace rdh::nodes
