#include "nodes/run/cli.h"

#include <ctime>
#include <filesystem>

#include "nodes/base/main_guard.h"
#include "nodes/base/process.h"
#include "nodes/run/network_main.h"
#include "nodes/run/yaml_section.h"

namespace rdh::nodes {
namespace {

std::string DefaultRunDir(const std::string& config_path, uint64_t seed) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + std::filesystem::path(config_path).stem().string() + "-s" +
         std::to_string(seed) + "-" + stamp;
}

}  // namespace

void AddRunOptions(CLI::App& app, RunArgs& a, bool run_folder) {
  app.add_option("--config", a.config, "YAML preset, e.g. config/cn3.yaml");
  app.add_option("--seed", a.seed, "master seed (overrides the preset's)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--set", a.overrides, "override a config value, key=value (repeatable)");
  if (run_folder) {
    app.add_option("--out", a.out, "run folder (default runs/<preset>-s<seed>-<time>)");
    app.add_option("--resume", a.resume, "continue the run in this folder from its checkpoint");
  }
}

RunConfig ResolveRun(RunArgs& a) {
  if (a.resume.empty() && a.config.empty()) {
    throw ConfigError("give --config PRESET (or --resume RUN_DIR)");
  }
  if (!a.resume.empty()) {
    if (!a.config.empty() || !a.out.empty() || a.seed >= 0) {
      throw ConfigError(
          "--resume takes the run's own config.yaml: drop --config, --out and --seed (use --set to "
          "change a value)");
    }
    RequireDirectory(a.resume, "--resume");
    const std::filesystem::path config = std::filesystem::path(a.resume) / "config.yaml";
    if (!std::filesystem::exists(config)) {
      throw RunFolderError("--resume " + a.resume + ": not a run folder (it has no config.yaml)");
    }
    a.config = config.string();
    a.out = a.resume;
  } else if (!a.config.empty()) {
    RequireReadableFile(a.config, "--config");
  }
  if (!a.out.empty() && std::filesystem::exists(a.out) && !std::filesystem::is_directory(a.out)) {
    throw ConfigError("--out " + a.out + ": is a file, not a folder");
  }
  if (a.seed >= 0) a.overrides.push_back("seed=" + std::to_string(a.seed));
  RunConfig config = LoadRunConfig(a.config, a.overrides);
  if (a.out.empty()) a.out = DefaultRunDir(a.config, config.seed);
  return config;
}

int RunProgram(int argc, char** argv, const std::string& description, bool run_folder,
               const std::function<void(CLI::App&)>& add_options,
               const std::function<int(const RunConfig&, const RunArgs&)>& body) {
  CLI::App app{description};
  RunArgs args;
  AddRunOptions(app, args, run_folder);
  if (add_options) add_options(app);
  AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);
  return RunNetworkMain([&] {
    const RunConfig config = ResolveRun(args);
    InstallStopHandlers();
    return body(config, args);
  });
}

}  // namespace rdh::nodes
