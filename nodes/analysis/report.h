#pragma once
// The comparison report over run folders (rdh_report, launch_scripts/reproduce.sh): Table 1 with
// mean +- std over seeds of the final test return beside the paper's numbers, every seed's value,
// the PI-only ablation, the rotation generalisation table, learning curves as PNG (gnuplot), and
// the budget and wall time of each run.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rdh::nodes {

struct RunConfig;
// How the report names a run's task (cn3, pp6, cn3_obst2) and algorithm (RDHNet, COMIX, ..., HPN;
// "RDHNet (zero vel.)" for the policy.static_velocity input that is not the default).
std::string TaskLabel(const RunConfig& config);
std::string AlgorithmLabel(const RunConfig& config);

struct RunRecord {
  std::filesystem::path dir;
  std::string task;       // cn3, pp3, ... (cn3_obst2 when the navigation task has obstacles)
  std::string algorithm;  // AlgorithmLabel
  uint64_t seed = 0;
  int64_t t_max = 0;                              // the run's configured budget
  std::vector<std::pair<int64_t, double>> curve;  // (env steps, mean test return) per evaluation
  double final_return = 0;  // test return of the last evaluation (one test of 10 episodes)
  double last5_return = 0;  // mean of the last 5 evaluations (fewer if the run has fewer), the
                            // running mean the authors' curves plot
  int64_t env_steps = 0;    // of the last evaluation
  double wall_time = 0;     // [s] of the last log row
  std::map<std::string, double> rotation;  // condition -> mean return (rdh_evaluate), if present
  // target task -> mean return of the trained and the untrained network there (rdh_evaluate
  // --task: transfer_<task>.tsv), if present
  std::map<std::string, std::pair<double, double>> transfer;
  // Latent compactness (rdh_evaluate --latent), if present: latent.tsv's ratio, and the file of
  // its PCA points.
  double latent_ratio = -1;
  std::filesystem::path latent_points;
  // A greedy episode drawn by rdh_render (episode.svg), if present.
  std::filesystem::path episode_svg;
};

// Reads one run folder (config.yaml, log.csv, optional rotation.tsv and transfer_*.tsv). Throws
// RunFolderError (ConfigError for config.yaml) naming the file on anything missing or malformed.
RunRecord ReadRun(const std::filesystem::path& dir);
// Every run folder (a folder holding config.yaml and log.csv) at or under each path, sorted.
std::vector<RunRecord> FindRuns(const std::vector<std::filesystem::path>& paths);

// The paper's Table 1 (section 5.2.1): mean and std (std < 0: not reported) per task and algorithm.
struct PaperCell {
  double mean = 0, std = -1;
};
const std::map<std::string, std::map<std::string, PaperCell>>& PaperTable1();
// The column order of the tables: Table 1's, then the ablation's HPN, then anything else.
std::vector<std::string> AlgorithmOrder(const std::vector<RunRecord>& runs);

struct ReportOptions {
  std::filesystem::path out;  // report.md, curves_<task>.png, ablation.png and the plot data
  int64_t budget = 0;         // env steps per run named in the report (0: the runs' own t_max)
  bool plots = true;          // run gnuplot
};
// Writes the report; returns the markdown. Throws std::runtime_error when gnuplot fails.
std::string WriteReport(const std::vector<RunRecord>& runs, const ReportOptions& options);

}  // namespace rdh::nodes
