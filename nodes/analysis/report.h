#pragma once
// The comparison report over run folders (rdh_report, launch_scripts/reproduce.sh): Table 1 with
// mean +- std over seeds of the final test return beside the paper's numbers (and table1.md, the
// README's form of it), the mean of the last 5 tests, the PI-only ablation, the rotation,
// zero-shot transfer and latent-compactness tables, every run with its budget and wall time,
// learning curves as PNG (gnuplot, report_plots.h) and a rendered episode per task.
//
// The runs are read once into a model (tasks, rows, cells); each section of report.md is written
// from it by its own function. A row is one entry of the row table (ReportRowOf): the algorithm,
// the network and RDHNet's input decide its label, the paper's row it stands beside, its column
// and its colour.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rdh::nodes {

struct RunConfig;

// A row of the report (a column of its Table 1).
struct ReportRow {
  // What the ablation (paper Fig. 5) compares: COMIX, then COMIX with the permutation-invariant
  // HPN utility, then RDHNet (permutation and rotation invariant).
  enum class Ablation { kNone, kComix, kHpn, kRdhNet };
  std::string label;       // RDHNet, RDHNet (relative vel.), COMIX, COVDN, ..., HPN
  std::string plot_label;  // in the plots' keys (COMIX+HPN for HPN)
  std::string paper;       // its row in the paper's Table 1 ("" where the paper has none)
  int order = 0;           // column order (ties: by label)
  int color = 0;           // gnuplot colour index, the same in every report
  Ablation ablation = Ablation::kNone;
  bool rdhnet = false;  // RDHNet with the default input: the run a task's rendered episode shows
};

// The row of a run with this configuration: a fixed one (RDHNet, COMIX, COVDN, FACMAC, MADDPG,
// IDDPG, HPN), RDHNet with another input ("RDHNet (relative vel.)", "RDHNet (direction x0.5
// vel.)"), or "<algorithm>+<network>" for any other pairing.
ReportRow ReportRowOf(const RunConfig& config);

// How the report names a run's task: cn3, pp6, cn3_obst2 (navigation with obstacles).
std::string TaskLabel(const RunConfig& config);
// ReportRowOf(config).label.
std::string AlgorithmLabel(const RunConfig& config);

struct RunRecord {
  std::filesystem::path dir;
  std::string task;  // TaskLabel
  // Where the task sorts: its scenario's place among the registered ones, then its team size.
  int scenario_index = 0, num_agents = 0;
  ReportRow row;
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

// Reads one run folder (config.yaml, log.csv, optional rotation.tsv, transfer_*.tsv, latent.tsv
// and episode.svg). Throws RunFolderError (ConfigError for config.yaml) naming the file on
// anything missing or malformed.
RunRecord ReadRun(const std::filesystem::path& dir);
// Every run folder (a folder holding config.yaml and log.csv) at or under each path, sorted.
std::vector<RunRecord> FindRuns(const std::vector<std::filesystem::path>& paths);

// The paper's Table 1 (section 5.2.1): mean and std (std < 0: not reported) per task and row.
struct PaperCell {
  double mean = 0, std = -1;
};
const std::map<std::string, std::map<std::string, PaperCell>>& PaperTable1();

// The runs, grouped: the tasks and rows present, in order, and each cell's runs.
struct ReportModel {
  std::vector<std::string> tasks;
  std::vector<ReportRow> rows;
  int64_t budget = 0;    // env steps per run named in the report
  double wall_time = 0;  // [s] summed over runs
  size_t run_count = 0;
  std::map<std::pair<std::string, std::string>, std::vector<const RunRecord*>> cells;
  // The runs of a task and row label (none: empty).
  const std::vector<const RunRecord*>& Runs(const std::string& task,
                                            const std::string& label) const;
  // The row whose ablation role is `a`, if present.
  const ReportRow* RowFor(ReportRow::Ablation a) const;
};
// `budget` > 0 names that budget; otherwise the longest run's.
ReportModel BuildModel(const std::vector<RunRecord>& runs, int64_t budget = 0);

struct ReportOptions {
  std::filesystem::path out;  // report.md, table1.md, curves_<task>.png, ablation.png, plot data
  int64_t budget = 0;         // env steps per run named in the report (0: the runs' own t_max)
  bool plots = true;          // run gnuplot
};
// Writes the report; returns report.md's text. Throws std::runtime_error when gnuplot fails.
std::string WriteReport(const std::vector<RunRecord>& runs, const ReportOptions& options);

}  // namespace rdh::nodes
