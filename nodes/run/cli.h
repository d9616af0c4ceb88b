#pragma once
// The command-line options every process shares: --config PRESET, --seed N, --set key=value, and
// for the processes that own a run folder --out DIR / --resume DIR.
#include <CLI/CLI.hpp>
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

}  // namespace rdh::nodes
