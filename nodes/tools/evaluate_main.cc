// rdh_evaluate: tests a trained run in one process.
//   rdh_evaluate RUN                  rotation generalisation: the same greedy episodes as trained,
//                                     on turned worlds, with body-frame observations (no
//                                     compass), and both -> RUN/rotation.tsv
//   rdh_evaluate RUN --task cn5       zero-shot transfer: the trained network (and the same
//   rdh_evaluate RUN --set sim.num_agents=5   network untrained) acting in another task or team
//                                     size -> RUN/transfer_<task>.tsv
//   rdh_evaluate RUN --latent         latent compactness: the spread of the utility's
//                                     representation over 36 turns of each of 20 observations,
//                                     against its spread between them -> RUN/latent.tsv and
//                                     RUN/latent_pca.dat (the points on two principal components)
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "nodes/analysis/latent.h"
#include "nodes/analysis/report.h"
#include "nodes/base/main_guard.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/evaluation.h"
#include "nodes/run/network_main.h"
#include "nodes/run/run_config.h"
#include "nodes/run/run_folder.h"

namespace {

// A preset given by name (cn5) or by path (config/cn5.yaml).
std::string PresetPath(const std::string& task) {
  if (task.empty() || std::filesystem::exists(task)) return task;
  const std::string named = "config/" + task + ".yaml";
  if (std::filesystem::exists(named)) return named;
  throw rdh::nodes::ConfigError("--task " + task + ": neither a file nor a preset name (config/" +
                                task + ".yaml does not exist)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Test a trained run: rotation generalisation (default), or zero-shot transfer to "
      "another task or team size (--task / --set)."};
  std::string run, task, out;
  std::vector<std::string> overrides;
  int episodes = 50;
  bool latent = false;
  rdh::nodes::LatentOptions latent_options;
  app.add_option("run", run, "run folder (config.yaml and model.rdhw)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--episodes", episodes, "episodes per condition")->check(CLI::PositiveNumber);
  app.add_option("--task", task,
                 "transfer: the target task's preset (name like cn5, or a file); "
                 "its sim section replaces the run's");
  app.add_option("--set", overrides,
                 "transfer: override a value of the target, key=value (repeatable)");
  app.add_flag("--latent", latent, "latent compactness instead of the rotation test");
  app.add_option("--observations", latent_options.observations, "latent: observations")
      ->check(CLI::Range(2, 100000));
  app.add_option("--angles", latent_options.angles, "latent: turns per observation")
      ->check(CLI::Range(2, 3600));
  app.add_option("--out", out,
                 "table file (default RUN/rotation.tsv or RUN/transfer_<task>.tsv; "
                 "'-' = print only)");
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunNetworkMain([&] {
    torch::set_num_threads(1);
    const std::filesystem::path dir(run);
    const rdh::nodes::RunConfig config = rdh::nodes::LoadRunConfig((dir / "config.yaml").string());
    std::string table;
    std::filesystem::path path = dir / "rotation.tsv";
    if (latent) {
      if (!task.empty() || !overrides.empty()) {
        throw rdh::nodes::ConfigError("--latent runs on the run's own task: drop --task and --set");
      }
      auto policy = rdh::nodes::LoadRunPolicy(config, dir / "model.rdhw");
      const rdh::nodes::LatentResult r =
          rdh::nodes::LatentCompactness(config, *policy, latent_options);
      table = rdh::nodes::LatentTable(r);
      path = dir / "latent.tsv";
      if (out != "-")
        rdh::nodes::WriteFileAtomically(dir / "latent_pca.dat", rdh::nodes::LatentPoints(r));
    } else if (task.empty() && overrides.empty()) {
      auto policy = rdh::nodes::LoadRunPolicy(config, dir / "model.rdhw");
      table = rdh::nodes::RotationTable(rdh::nodes::EvaluateRotations(config, *policy, episodes));
    } else {
      const rdh::nodes::RunConfig target =
          rdh::nodes::TransferConfig(config, PresetPath(task), overrides);
      std::vector<rdh::nodes::ConditionResult> results;
      for (const bool untrained : {false, true}) {
        auto policy = rdh::nodes::LoadTransferPolicy(config, target, dir / "model.rdhw", untrained);
        results.push_back(rdh::nodes::EvaluateGreedy(target, *policy, episodes,
                                                     untrained ? "untrained" : "transferred"));
      }
      table = rdh::nodes::RotationTable(results);
      const std::string label = rdh::nodes::TaskLabel(target);
      std::printf("%s (%s) -> %s, %d episodes\n", rdh::nodes::TaskLabel(config).c_str(),
                  rdh::nodes::AlgorithmLabel(config).c_str(), label.c_str(), episodes);
      path = dir / ("transfer_" + label + ".tsv");
    }
    std::fputs(table.c_str(), stdout);
    if (out != "-") {
      if (!out.empty()) path = out;
      rdh::nodes::WriteFileAtomically(path, table);
    }
    return 0;
  });
}
