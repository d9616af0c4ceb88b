#include "nodes/base/main_guard.h"

#include <cstdio>
#include <exception>

#include "nodes/base/input_error.h"

namespace rdh::nodes {
namespace {

bool verbose = false;

void PrintDetail(const InputError& e) {
  if (e.detail().empty()) return;
  if (verbose) {
    std::fprintf(stderr, "  detail: %s\n", e.detail().c_str());
  } else {
    std::fprintf(stderr, "  (--verbose shows the library's message)\n");
  }
}

}  // namespace

void AddVerboseFlag(CLI::App& app) {
  app.add_flag("--verbose", verbose, "on an input error, also print the library's own message");
}

int ExitOnParseError(CLI::App& app, const CLI::ParseError& e) { return app.exit(e) == 0 ? 0 : 2; }

int RunMain(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "config error: %s\n", e.what());
    PrintDetail(e);
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    PrintDetail(e);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace rdh::nodes
