// rdh_evaluate: the rotation generalisation test of a trained run, in one process. Plays the same
// greedy episodes as trained, on randomly turned worlds, with body-frame observations (no compass)
// and with both; prints the table and writes it to RUN/rotation.tsv.
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <cstdio>
#include <fstream>

#include "nodes/evaluation.h"
#include "nodes/main_guard.h"
#include "nodes/run_config.h"
#include "policy/allocator.h"

int main(int argc, char** argv) {
  rdh::policy::KeepTensorMemoryInProcess();
  CLI::App app{"Rotation generalisation of a trained run: the same greedy episodes as trained, on "
               "turned worlds, in body frame (no compass), and both."};
  std::string run;
  int episodes = 50;
  std::string out;
  app.add_option("run", run, "run folder (config.yaml and model.rdhw)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--episodes", episodes, "episodes per condition")->check(CLI::PositiveNumber);
  app.add_option("--out", out, "table file (default RUN/rotation.tsv; '-' = print only)");
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunMain([&] {
    torch::set_num_threads(1);
    const std::filesystem::path dir(run);
    const rdh::nodes::RunConfig config = rdh::nodes::LoadRunConfig((dir / "config.yaml").string());
    auto policy = rdh::nodes::LoadRunPolicy(config, dir / "model.rdhw");
    const std::string table =
        rdh::nodes::RotationTable(rdh::nodes::EvaluateRotations(config, *policy, episodes));
    std::fputs(table.c_str(), stdout);
    if (out != "-") {
      const std::filesystem::path path = out.empty() ? dir / "rotation.tsv" : std::filesystem::path(out);
      const std::filesystem::path tmp = path.string() + ".tmp";
      {
        std::ofstream f(tmp);
        f << table;
        if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
      }
      std::filesystem::rename(tmp, path);
    }
    return 0;
  });
}
