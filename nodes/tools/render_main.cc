// rdh_render: greedy episodes of a trained run drawn as an animated SVG (nodes/render.h), the
// run's own evaluation episodes, acted as its evaluations act.
//   rdh_render RUN [--episodes N] [--out FILE]   -> RUN/episode.svg by default
//   rdh_render RUN --still STEP --out FILE       one frame, no animation (screenshots)
//   --positions FILE                              where every entity is in every frame (TSV)
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "nodes/analysis/render.h"
#include "nodes/analysis/report.h"
#include "nodes/base/files.h"
#include "nodes/base/input_error.h"
#include "nodes/base/main_guard.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/evaluation.h"
#include "nodes/run/network_main.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/run_config.h"
#include "nodes/run/seeds.h"
#include "policy/cem.h"
#include "sim/env.h"

int main(int argc, char** argv) {
  CLI::App app{"Draw greedy episodes of a trained run as an animated SVG."};
  std::string run, out, positions;
  int episodes = 1, still = -1;
  rdh::nodes::SvgOptions svg;
  app.add_option("run", run, "run folder (config.yaml and model.rdhw)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--episodes", episodes, "greedy episodes to draw, one after the other")
      ->check(CLI::Range(1, 1000));
  app.add_option("--out", out, "SVG file to write (default RUN/episode.svg)");
  app.add_option("--still", still, "draw only this frame (0 = the start), without animation")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--positions", positions,
                 "also write every entity's position in every frame (TSV)");
  app.add_option("--size", svg.size, "width and height of the drawn world [px]")
      ->check(CLI::Range(100, 4000));
  app.add_option("--step-seconds", svg.step_seconds, "time each step is on screen [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--trail", svg.trail, "steps of trail behind each moving entity")
      ->check(CLI::NonNegativeNumber);
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunNetworkMain([&] {
    namespace nodes = rdh::nodes;
    const std::filesystem::path dir(run);
    const nodes::RunConfig config = nodes::LoadRunConfig((dir / "config.yaml").string());
    torch::set_num_threads(1);
    auto policy = nodes::LoadRunPolicy(config, dir / "model.rdhw");
    rdh::sim::Env env(nodes::EvaluationEnvConfig(config));
    nodes::ObsBatchBuilder builder(nodes::MakePolicyLayout(env), env.num_agents());
    // The draws of the run's evaluations: CEM and the references from the same seeds.
    rdh::policy::Cem cem(config.policy.cem, nodes::seeds::Acting(config.seed));
    nodes::seeds::SeedReferences(*policy, nodes::seeds::References(config.seed));
    nodes::Rendering r;
    r.title = config.env.scenario + ", " + std::to_string(env.num_agents()) +
              " agents: " + nodes::AlgorithmLabel(config) + ", seed " + std::to_string(config.seed);
    r.entities = env.world().defs();
    double total = 0;
    for (int e = 0; e < episodes; ++e) {
      total += nodes::GreedyEpisode(env, *policy, cem, builder,
                                    [&](const rdh::sim::Env& w, auto, double ret) {
                                      nodes::RenderFrame f{e, w.episode_step(), ret, {}};
                                      for (const auto& s : w.world().states())
                                        f.pos.push_back(s.pos);
                                      r.frames.push_back(std::move(f));
                                    });
    }
    svg.still = still;
    if (still >= static_cast<int>(r.frames.size())) {
      throw nodes::InputError("--still " + std::to_string(still) + ": the episodes have " +
                              std::to_string(r.frames.size()) + " frames (0.." +
                              std::to_string(r.frames.size() - 1) + ")");
    }
    if (out.empty()) out = (dir / "episode.svg").string();
    rdh::nodes::WriteFileAtomically(out, nodes::RenderSvg(r, svg));
    if (!positions.empty()) rdh::nodes::WriteFileAtomically(positions, nodes::PositionsTsv(r, svg));
    std::printf("%s: %d episode%s, %zu frames, mean return %.2f\n", out.c_str(), episodes,
                episodes == 1 ? "" : "s", r.frames.size(), total / episodes);
    return 0;
  });
}
