#pragma once
// The exit-code contract of every process main: 0 success, 2 a user's input that cannot be used
// (a configuration mistake, a bad path, a damaged run folder: one line, no stack trace), 1 any
// other failure. Processes that run networks wrap their body in RunNetworkMain
// (nodes/run/network_main.h), which also strips LibTorch's C++ frames from its messages.
#include <CLI/CLI.hpp>
#include <functional>

namespace rdh::nodes {

int RunMain(const std::function<int()>& body);

// Adds --verbose to `app`: RunMain then also prints the library's own message behind an input
// error (for example LibTorch's reason for rejecting a checkpoint).
void AddVerboseFlag(CLI::App& app);

// CLI11's message for a command-line mistake, then exit code 2 (0 for --help and --version).
int ExitOnParseError(CLI::App& app, const CLI::ParseError& e);

}  // namespace rdh::nodes

// Parses the command line of `main`: a mistake exits 2, like every other input error.
#define RDH_PARSE(app, argc, argv)                 \
  try {                                            \
    (app).parse((argc), (argv));                   \
  } catch (const CLI::ParseError& e) {             \
    return rdh::nodes::ExitOnParseError((app), e); \
  }
