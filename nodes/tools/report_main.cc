// rdh_report: the comparison report over run folders (Table 1 beside the paper's, every seed, the
// ablation, the rotation table, learning-curve PNGs).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "nodes/analysis/report.h"
#include "nodes/base/input_error.h"
#include "nodes/base/main_guard.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Report over run folders: Table 1 (mean ± std over seeds beside the paper's), every "
      "seed, the ablation, rotation generalisation, learning curves as PNG."};
  std::vector<std::string> paths;
  rdh::nodes::ReportOptions options;
  std::string out = "report";
  app.add_option("runs", paths, "run folders, or folders holding them")->required();
  app.add_option("--out", out, "output folder (report.md and PNGs)");
  app.add_option("--budget", options.budget,
                 "env steps per run to name in the report (default: the runs' own)");
  bool no_plots = false;
  app.add_flag("--no-plots", no_plots, "tables only (no gnuplot)");
  rdh::nodes::AddVerboseFlag(app);
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunMain([&] {
    options.out = out;
    options.plots = !no_plots;
    std::vector<std::filesystem::path> p(paths.begin(), paths.end());
    const auto runs = rdh::nodes::FindRuns(p);
    if (runs.empty())
      throw rdh::nodes::RunFolderError(
          "no run folders (config.yaml + log.csv) under the given paths");
    const std::string md = rdh::nodes::WriteReport(runs, options);
    std::fputs(md.c_str(), stdout);
    std::fprintf(stderr, "rdh_report: %zu runs -> %s/report.md\n", runs.size(), out.c_str());
    return 0;
  });
}
