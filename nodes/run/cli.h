#pragma once
// The command-line options every process shares: --config PRESET, --seed N, --set key=value, and
// for the processes that own a run folder --out DIR / --resume DIR.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "nodes/run/run_config.h"

namespace rdh::nodes {

struct RunArgs {
  std::string config, out, resume;
  std::vector<std::string> overrides;
  int64_t seed = -1;
};

// Adds the options; `run_folder` adds --out and --resume.
void AddRunOptions(CLI::App& app, RunArgs& args, bool run_folder);

// The resolved configuration (ConfigError on mistakes). With --resume, the run's own config.yaml
// is read and args.out becomes the run folder; without --out, runs/<preset>-s<seed>-<time>.
RunConfig ResolveRun(RunArgs& args);

// The main of a program that runs one configured run (rdh_train and the three DDS nodes): the
// shared options (with --out/--resume when `run_folder`) and --verbose beside the program's own
// (`add_options`), then, under RunNetworkMain with stop signals installed, `body` with the
// resolved configuration. A command-line mistake exits 2, like every input error.
int RunProgram(int argc, char** argv, const std::string& description, bool run_folder,
               const std::function<void(CLI::App&)>& add_options,
               const std::function<int(const RunConfig&, const RunArgs&)>& body);

}  // namespace rdh::nodes
