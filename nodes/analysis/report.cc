#include "nodes/analysis/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "nodes/analysis/report_plots.h"
#include "nodes/base/stats.h"
#include "nodes/run/run_config.h"
#include "nodes/run/run_folder.h"
#include "sim/scenario.h"

namespace rdh::nodes {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, sep)) out.push_back(cell);
  return out;
}

double Number(const std::string& text, const fs::path& file, int line, const std::string& column) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw RunFolderError(file.string() + ":" + std::to_string(line) + ": column " + column +
                         " is not a number: '" + text + "'");
  }
  return v;
}

std::string Fixed(double v, int digits = 2) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string MeanStdText(const std::vector<double>& v) {
  if (v.empty()) return "";
  const auto [m, s] = MeanAndStd(v);
  return v.size() > 1 ? Fixed(m) + " ± " + Fixed(s) : Fixed(m);
}

// The paper's cell for a task and row, if it has one.
const PaperCell* PaperCellOf(const std::string& task, const ReportRow& row) {
  const auto& t = PaperTable1();
  const auto r = t.find(task);
  if (r == t.end() || row.paper.empty()) return nullptr;
  const auto cell = r->second.find(row.paper);
  return cell == r->second.end() ? nullptr : &cell->second;
}

std::string PaperText(const PaperCell& c) {
  return c.std >= 0 ? Fixed(c.mean) + " ± " + Fixed(c.std) : Fixed(c.mean);
}

std::vector<double> Finals(const std::vector<const RunRecord*>& rs) {
  std::vector<double> v;
  for (const RunRecord* r : rs) v.push_back(r->final_return);
  return v;
}

std::vector<double> Last5s(const std::vector<const RunRecord*>& rs) {
  std::vector<double> v;
  for (const RunRecord* r : rs) v.push_back(r->last5_return);
  return v;
}

// The rows every report knows, by (algorithm, network); RDHNet's other inputs are rows of their
// own (ReportRowOf). Colours follow this order, so a row keeps its colour in every report.
struct FixedRow {
  Algorithm algorithm;
  NetworkKind network;  // the utility (COMIX, COVDN) or the actor (FACMAC, MADDPG, IDDPG)
  ReportRow row;
  NetworkKind critic = NetworkKind::kMlp;  // FACMAC's and IDDPG's per-agent critic
};
const std::vector<FixedRow>& FixedRows() {
  using A = ReportRow::Ablation;
  static const std::vector<FixedRow> rows = {
      {Algorithm::kComix,
       NetworkKind::kRdhNet,
       {"RDHNet", "RDHNet", "RDHNet", 0, 1, A::kRdhNet, true}},
      {Algorithm::kComix, NetworkKind::kMlp, {"COMIX", "COMIX", "COMIX", 10, 3, A::kComix, false}},
      {Algorithm::kCovdn, NetworkKind::kMlp, {"COVDN", "COVDN", "COVDN", 11, 4, A::kNone, false}},
      {Algorithm::kFacmac,
       NetworkKind::kMlp,
       {"FACMAC", "FACMAC", "FACMAC", 12, 5, A::kNone, false}},
      {Algorithm::kMaddpg,
       NetworkKind::kMlp,
       {"MADDPG", "MADDPG", "MADDPG", 13, 6, A::kNone, false}},
      {Algorithm::kIddpg, NetworkKind::kMlp, {"IDDPG", "IDDPG", "IDDPG", 14, 7, A::kNone, false}},
      {Algorithm::kComix, NetworkKind::kHpn, {"HPN", "COMIX+HPN", "", 15, 8, A::kHpn, false}},
      // RDHNet's encoder as the actor of the actor-critic baselines (the paper's future work).
      {Algorithm::kFacmac,
       NetworkKind::kRdhNet,
       {"FACMAC (RDHNet actor)", "FACMAC+RDHNet", "", 16, 10, A::kNone, false}},
      {Algorithm::kMaddpg,
       NetworkKind::kRdhNet,
       {"MADDPG (RDHNet actor)", "MADDPG+RDHNet", "", 17, 11, A::kNone, false}},
      {Algorithm::kIddpg,
       NetworkKind::kRdhNet,
       {"IDDPG (RDHNet actor)", "IDDPG+RDHNet", "", 18, 12, A::kNone, false}},
      {Algorithm::kFacmac,
       NetworkKind::kRdhNet,
       {"FACMAC (RDHNet actor, critic)", "FACMAC+RDHNet x2", "", 19, 13, A::kNone, false},
       NetworkKind::kRdhNet},
      {Algorithm::kIddpg,
       NetworkKind::kRdhNet,
       {"IDDPG (RDHNet actor, critic)", "IDDPG+RDHNet x2", "", 20, 14, A::kNone, false},
       NetworkKind::kRdhNet},
  };
  return rows;
}

// ---- the sections of report.md, each from the model
// ----------------------------------------------

void WriteHeader(std::ostream& md, const ReportModel& m) {
  md << "# Table 1, reproduced\n\n";
  md << m.run_count << " runs, " << m.budget << " env steps each (the paper: 300k-2M per run); "
     << "total training wall time " << Fixed(m.wall_time / 60.0, 1) << " min (sum over runs).\n\n";
}

void TableHead(std::ostream& md, const ReportModel& m) {
  md << "| task |";
  for (const ReportRow& row : m.rows) md << " " << row.label << " |";
  md << "\n|---|";
  for (size_t i = 0; i < m.rows.size(); ++i) md << "---|";
  md << "\n";
}

void WriteTable1(std::ostream& md, const ReportModel& m) {
  md << "Final test return (the last evaluation of each run), mean ± std over seeds (divisor n, as "
        "np.std), "
        "beside the paper's Table 1 in parentheses.\n\n";
  TableHead(md, m);
  for (const std::string& t : m.tasks) {
    md << "| " << t << " |";
    for (const ReportRow& row : m.rows) {
      const auto& rs = m.Runs(t, row.label);
      std::string cell = MeanStdText(Finals(rs));
      if (!rs.empty()) cell += " (n=" + std::to_string(rs.size()) + ")";
      if (const PaperCell* p = PaperCellOf(t, row))
        cell += (cell.empty() ? "" : "<br>") + std::string("(paper ") + PaperText(*p) + ")";
      md << " " << cell << " |";
    }
    md << "\n";
  }
}

void WriteLast5(std::ostream& md, const ReportModel& m) {
  md << "\nMean of the last 5 tests of each run (the running mean the authors' learning curves "
        "plot; less noisy than one test of 10 episodes), mean ± std over seeds.\n\n";
  TableHead(md, m);
  for (const std::string& t : m.tasks) {
    md << "| " << t << " |";
    for (const ReportRow& row : m.rows)
      md << " " << MeanStdText(Last5s(m.Runs(t, row.label))) << " |";
    md << "\n";
  }
}

// table1.md: the final tests as the README shows them, one decimal (one rounding, from the mean
// and std themselves), the best mean of each task in bold, the paper's row under it as printed
// (none for a task the paper has no figure for).
std::string CompactTable1(const ReportModel& m) {
  std::ostringstream out;
  TableHead(out, m);
  for (const std::string& t : m.tasks) {
    std::string best;
    double best_mean = -1e300;
    for (const ReportRow& row : m.rows) {
      const std::vector<double> v = Finals(m.Runs(t, row.label));
      if (!v.empty() && MeanAndStd(v).mean > best_mean) {
        best_mean = MeanAndStd(v).mean;
        best = row.label;
      }
    }
    out << "| " << t << " |";
    for (const ReportRow& row : m.rows) {
      const std::vector<double> v = Finals(m.Runs(t, row.label));
      std::string cell;
      if (!v.empty()) {
        const MeanStd s = MeanAndStd(v);
        cell = Fixed(s.mean, 1) + (v.size() > 1 ? " ± " + Fixed(s.std, 1) : "");
        if (row.label == best) cell = "**" + cell + "**";
      }
      out << " " << cell << " |";
    }
    out << "\n";
    // The paper's row, where the paper has a figure for the task (cn10 and the like it has not).
    const auto has_paper = [&](const ReportRow& row) { return PaperCellOf(t, row) != nullptr; };
    if (std::none_of(m.rows.begin(), m.rows.end(), has_paper)) continue;
    out << "| " << t << ", paper |";
    for (const ReportRow& row : m.rows) {
      const PaperCell* p = PaperCellOf(t, row);
      out << " " << (p != nullptr ? PaperText(*p) : "") << " |";
    }
    out << "\n";
  }
  return out.str();
}

void WriteAblation(std::ostream& md, const ReportModel& m) {
  md << "\n## Ablation (paper Fig. 5): permutation invariance, then rotation invariance\n\n";
  md << "| task | COMIX | COMIX + HPN (PI only) | RDHNet (PI and RI) |\n|---|---|---|---|\n";
  for (const std::string& t : m.tasks) {
    md << "| " << t << " |";
    for (const auto role :
         {ReportRow::Ablation::kComix, ReportRow::Ablation::kHpn, ReportRow::Ablation::kRdhNet}) {
      const ReportRow* row = m.RowFor(role);
      md << " " << (row != nullptr ? MeanStdText(Finals(m.Runs(t, row->label))) : "") << " |";
    }
    md << "\n";
  }
}

void WriteRotation(std::ostream& md, const ReportModel& m) {
  md << "\n## Rotation generalisation (rdh_evaluate)\n\n"
        "Mean greedy return over the same evaluation episodes: as trained (world), on worlds "
        "turned by a random angle (rotated), with body-frame observations and a random heading "
        "per agent (body: no compass), and both; mean ± std over seeds. The last column is the "
        "change from world to rotated + body.\n\n";
  md << "| task | algorithm | world | rotated | body | rotated + body | change |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const std::string& t : m.tasks) {
    for (const ReportRow& row : m.rows) {
      std::map<std::string, std::vector<double>> by;
      std::vector<double> change;
      for (const RunRecord* r : m.Runs(t, row.label)) {
        if (r->rotation.empty()) continue;
        for (const auto& [k, v] : r->rotation) by[k].push_back(v);
        if (r->rotation.count("world") && r->rotation.count("rotated_body"))
          change.push_back(r->rotation.at("rotated_body") - r->rotation.at("world"));
      }
      if (by.empty()) continue;
      md << "| " << t << " | " << row.label << " |";
      for (const char* k : {"world", "rotated", "body", "rotated_body"})
        md << " " << MeanStdText(by[k]) << " |";
      md << " " << MeanStdText(change) << " |\n";
    }
  }
}

void WriteTransfer(std::ostream& md, const ReportModel& m) {
  md << "\n## Zero-shot transfer (rdh_evaluate --task)\n\n"
        "Greedy return of a network trained on one task acting, unchanged, in another (the same "
        "evaluation episodes for each column), mean ± std over seeds: the trained network, the "
        "same network untrained, and a run of the same algorithm trained on the target itself "
        "(its rotation evaluation's as-trained condition; the mean of its last 5 tests where "
        "that is missing).\n\n";
  md << "| trained on | algorithm | acting in | transferred | untrained | trained on the target "
        "|\n"
        "|---|---|---|---|---|---|\n";
  for (const std::string& t : m.tasks) {
    for (const ReportRow& row : m.rows) {
      std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> by_target;
      for (const RunRecord* r : m.Runs(t, row.label)) {
        for (const auto& [target, v] : r->transfer) {
          by_target[target].first.push_back(v.first);
          by_target[target].second.push_back(v.second);
        }
      }
      for (const auto& [target, v] : by_target) {
        std::vector<double> native;
        for (const RunRecord* r : m.Runs(target, row.label))
          native.push_back(r->rotation.count("world") ? r->rotation.at("world") : r->last5_return);
        md << "| " << t << " | " << row.label << " | " << target << " | " << MeanStdText(v.first)
           << " | " << MeanStdText(v.second) << " | " << MeanStdText(native) << " |\n";
      }
    }
  }
}

void WriteLatent(std::ostream& md, const ReportModel& m) {
  md << "\n## Latent compactness (rdh_evaluate --latent; the paper's appendix C)\n\n"
        "The representation the utility's head reads, for agent 0's observations of greedy "
        "episodes, each turned by 36 angles about the origin: the ratio of its spread over one "
        "observation's turns to its spread between the observations at one angle (root of the "
        "mean squared distances to the mean), mean ± std over seeds. 0 is a representation the "
        "turn does not move; about 1, one the turn moves as much as another observation "
        "would.\n\n"
        "| task | algorithm | ratio | seeds |\n|---|---|---|---|\n";
  for (const std::string& t : m.tasks) {
    for (const ReportRow& row : m.rows) {
      std::vector<double> v;
      for (const RunRecord* r : m.Runs(t, row.label)) {
        if (r->latent_ratio >= 0) v.push_back(r->latent_ratio);
      }
      if (v.empty()) continue;
      const auto [mean, sd] = MeanAndStd(v);
      char cell[96];
      std::snprintf(cell, sizeof cell, v.size() > 1 ? "%.3g ± %.2g" : "%.3g", mean, sd);
      md << "| " << t << " | " << row.label << " | " << cell << " | " << v.size() << " |\n";
    }
  }
}

void WriteEveryRun(std::ostream& md, const ReportModel& m) {
  md << "\n## Every run\n\n| task | algorithm | seed | final test return | mean of last 5 tests | "
        "env steps | wall time [s] | folder |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& t : m.tasks) {
    for (const ReportRow& row : m.rows) {
      for (const RunRecord* r : m.Runs(t, row.label)) {
        md << "| " << t << " | " << row.label << " | " << r->seed << " | " << Fixed(r->final_return)
           << " | " << Fixed(r->last5_return) << " | " << r->env_steps << " | "
           << Fixed(r->wall_time, 0) << " | "
           << (r->dir.parent_path().filename() / r->dir.filename()).string() << " |\n";
      }
    }
  }
}

// One drawn episode per task, of a typical run: among RDHNet's runs with one (else the first
// row's), the median by final test return (the lower one of an even count), so neither the best
// seed nor one that never learnt stands for the task. A run folder under the report's links its
// own file; any other is copied beside the report, so that the report folder stands on its own.
void WriteEpisodes(std::ostream& md, const ReportModel& m, const fs::path& out) {
  std::vector<const RunRecord*> episodes;
  for (const std::string& t : m.tasks) {
    std::vector<const RunRecord*> drawn;
    for (const ReportRow& row : m.rows) {
      for (const RunRecord* r : m.Runs(t, row.label)) {
        if (!r->episode_svg.empty()) drawn.push_back(r);
      }
    }
    if (drawn.empty()) continue;
    std::sort(drawn.begin(), drawn.end(),
              [](const RunRecord* a, const RunRecord* b) { return a->dir < b->dir; });
    const auto rdhnet = [](const RunRecord* r) { return r->row.rdhnet; };
    const std::string label = std::any_of(drawn.begin(), drawn.end(), rdhnet)
                                  ? (*std::find_if(drawn.begin(), drawn.end(), rdhnet))->row.label
                                  : drawn.front()->row.label;
    std::erase_if(drawn, [&label](const RunRecord* r) { return r->row.label != label; });
    std::sort(drawn.begin(), drawn.end(), [](const RunRecord* a, const RunRecord* b) {
      return std::pair(a->final_return, a->seed) < std::pair(b->final_return, b->seed);
    });
    episodes.push_back(drawn[(drawn.size() - 1) / 2]);
  }
  if (episodes.empty()) return;
  md << "\n## Rendered episodes (rdh_render)\n\nOne greedy evaluation episode per task of a "
        "trained run (RDHNet's median seed by final test return, where RDHNet has one drawn), "
        "as an animated SVG (open it in a browser).\n\n";
  for (const RunRecord* r : episodes) {
    const fs::path rel =
        fs::weakly_canonical(r->episode_svg).lexically_relative(fs::weakly_canonical(out));
    std::string name = rel.generic_string();
    if (rel.empty() || *rel.begin() == "..") {
      name = "episode_" + r->task + ".svg";
      fs::copy_file(r->episode_svg, out / name, fs::copy_options::overwrite_existing);
    }
    md << "![" << r->task << " " << r->row.label << " seed " << r->seed << ", final test "
       << Fixed(r->final_return) << "](" << name << ")\n\n";
  }
}

bool Any(const std::vector<RunRecord>& runs, bool (*has)(const RunRecord&)) {
  return std::any_of(runs.begin(), runs.end(), has);
}

}  // namespace

ReportRow ReportRowOf(const RunConfig& c) {
  const Algorithm a = c.learner.algorithm;
  const NetworkKind net = c.policy.network;
  for (const FixedRow& f : FixedRows()) {
    if (f.algorithm != a || f.network != net || f.critic != c.learner.critic) continue;
    // An MLP actor squashed into the disk (the control for RDHNet's actor) is a row of its own.
    if (IsActorCritic(a) && net == NetworkKind::kMlp &&
        c.policy.actor_squash == policy::CemSquash::kDisk) {
      return {f.row.label + " (MLP actor, disk)",
              f.row.plot_label + " disk",
              "",
              f.row.order + 10,
              0,
              ReportRow::Ablation::kNone,
              false};
    }
    if (!f.row.rdhnet) return f.row;
    // RDHNet with an input other than the default is a row of its own (reproduce.sh
    // rdhnet_<input>).
    const PolicySection defaults;
    if (c.policy.static_velocity == defaults.static_velocity &&
        c.policy.static_velocity_scale == defaults.static_velocity_scale) {
      return f.row;
    }
    std::ostringstream label;
    label << "RDHNet (" << policy::StaticVelocityName(c.policy.static_velocity);
    if (c.policy.static_velocity_scale != 1.0) label << " x" << c.policy.static_velocity_scale;
    label << " vel.)";
    // The authors' input and the direction-only one keep a colour; other inputs get theirs in
    // the report (BuildModel).
    const bool unscaled = c.policy.static_velocity_scale == 1.0;
    const int color = !unscaled                                                        ? 0
                      : c.policy.static_velocity == policy::StaticVelocity::kRelative  ? 2
                      : c.policy.static_velocity == policy::StaticVelocity::kDirection ? 9
                                                                                       : 0;
    return {label.str(), label.str(), "", 1, color, ReportRow::Ablation::kNone, false};
  }
  std::string label = AlgorithmName(a) + "+" + std::string(NetworkKindName(net));
  if (c.learner.critic != NetworkKind::kMlp)
    label += " (" + std::string(NetworkKindName(c.learner.critic)) + " critic)";
  return {label, label, "", 100, 0, ReportRow::Ablation::kNone, false};
}

std::string TaskLabel(const RunConfig& c) {
  std::string t =
      sim::FindScenario(c.env.scenario).task_prefix + std::to_string(c.env.params.num_agents);
  // Obstacles are part of predator-prey's task; in navigation they are a variant.
  if (c.env.scenario == "navigation" && c.env.params.num_obstacles > 0) {
    t += "_obst" + std::to_string(c.env.params.num_obstacles);
  }
  return t;
}

std::string AlgorithmLabel(const RunConfig& c) { return ReportRowOf(c).label; }

const std::map<std::string, std::map<std::string, PaperCell>>& PaperTable1() {
  static const std::map<std::string, std::map<std::string, PaperCell>> table = {
      {"cn3",
       {{"RDHNet", {-36.50, 0.80}},
        {"COMIX", {-49.48, 3.19}},
        {"COVDN", {-39.65, 1.93}},
        {"FACMAC", {-172.66, 36.52}},
        {"MADDPG", {-48.11, 3.79}},
        {"IDDPG", {-62.20, 3.70}}}},
      {"cn5",
       {{"RDHNet", {-48.17, 3.73}},
        {"COMIX", {-76.54, 7.76}},
        {"COVDN", {-69.69, 3.84}},
        {"FACMAC", {-141.53, 33.84}},
        {"MADDPG", {-80.95, 3.75}},
        {"IDDPG", {-92.11, -1}}}},
      {"cn7",
       {{"RDHNet", {-61.91, 4.05}},
        {"COMIX", {-97.41, 9.47}},
        {"COVDN", {-88.91, 2.36}},
        {"FACMAC", {-211.83, 115.19}},
        {"MADDPG", {-97.43, 4.28}},
        {"IDDPG", {-117.51, 15.39}}}},
      {"pp3",
       {{"RDHNet", {115.41, 17.23}},
        {"COMIX", {74.64, 56.78}},
        {"COVDN", {125.44, 28.60}},
        {"FACMAC", {22.26, 23.88}},
        {"MADDPG", {20.63, 39.21}},
        {"IDDPG", {7.01, 8.5}}}},
      {"pp6",
       {{"RDHNet", {280.80, 16.35}},
        {"COMIX", {15.39, 9.26}},
        {"COVDN", {65.82, 55.98}},
        {"FACMAC", {38.86, 45.96}},
        {"MADDPG", {8.43, 4.96}},
        {"IDDPG", {13.03, 4.01}}}},
  };
  return table;
}

RunRecord ReadRun(const fs::path& dir) {
  RunRecord r;
  r.dir = dir;
  const RunConfig c = LoadRunConfig((dir / "config.yaml").string());
  r.task = TaskLabel(c);
  r.row = ReportRowOf(c);
  r.num_agents = c.env.params.num_agents;
  const auto& scenarios = sim::RegisteredScenarios();
  for (size_t i = 0; i < scenarios.size(); ++i) {
    if (scenarios[i].name == c.env.scenario) r.scenario_index = static_cast<int>(i);
  }
  r.seed = c.seed;
  r.t_max = c.learner.t_max;
  const fs::path log = dir / "log.csv";
  std::ifstream in(log);
  if (!in) throw RunFolderError(log.string() + ": cannot open the run's log");
  std::string line;
  if (!std::getline(in, line)) throw RunFolderError(log.string() + ": empty log");
  const std::vector<std::string> header = Split(line, ',');
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw RunFolderError(log.string() + ": no column " + name);
    return static_cast<size_t>(it - header.begin());
  };
  const size_t c_steps = column("env_steps"), c_test = column("test_return_mean"),
               c_wall = column("wall_time");
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = Split(line, ',');
    if (cells.size() != header.size()) {
      throw RunFolderError(log.string() + ":" + std::to_string(n) + ": " +
                           std::to_string(cells.size()) + " columns, the header has " +
                           std::to_string(header.size()));
    }
    const double steps = Number(cells[c_steps], log, n, "env_steps");
    const double test =
        cells[c_test] == "nan" ? NAN : Number(cells[c_test], log, n, "test_return_mean");
    r.wall_time = Number(cells[c_wall], log, n, "wall_time");
    if (std::isfinite(test)) r.curve.emplace_back(static_cast<int64_t>(steps), test);
  }
  if (r.curve.empty()) throw RunFolderError(log.string() + ": no evaluation row");
  r.env_steps = r.curve.back().first;
  r.final_return = r.curve.back().second;
  const size_t last = std::min<size_t>(5, r.curve.size());
  r.last5_return = 0;
  for (size_t i = r.curve.size() - last; i < r.curve.size(); ++i)
    r.last5_return += r.curve[i].second;
  r.last5_return /= static_cast<double>(last);
  const fs::path rot = dir / "rotation.tsv";
  if (fs::exists(rot)) {
    std::ifstream t(rot);
    std::getline(t, line);  // header
    for (int n = 2; std::getline(t, line); ++n) {
      const std::vector<std::string> cells = Split(line, '\t');
      if (cells.size() < 3)
        throw RunFolderError(rot.string() + ":" + std::to_string(n) + ": too few columns");
      r.rotation[cells[0]] = Number(cells[2], rot, n, "mean");
    }
  }
  const fs::path latent = dir / "latent.tsv";
  if (fs::exists(latent)) {
    std::ifstream t(latent);
    std::getline(t, line);  // header
    const std::vector<std::string> cells =
        std::getline(t, line) ? Split(line, '\t') : std::vector<std::string>{};
    if (cells.size() != 6) throw RunFolderError(latent.string() + ":2: needs 6 columns");
    r.latent_ratio = Number(cells[5], latent, 2, "ratio");
    if (fs::exists(dir / "latent_pca.dat")) r.latent_points = dir / "latent_pca.dat";
  }
  if (fs::exists(dir / "episode.svg")) r.episode_svg = dir / "episode.svg";
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("transfer_", 0) != 0 || e.path().extension() != ".tsv") continue;
    std::ifstream t(e.path());
    std::getline(t, line);  // header
    std::map<std::string, double> means;
    for (int n = 2; std::getline(t, line); ++n) {
      const std::vector<std::string> cells = Split(line, '\t');
      if (cells.size() < 3)
        throw RunFolderError(e.path().string() + ":" + std::to_string(n) + ": too few columns");
      means[cells[0]] = Number(cells[2], e.path(), n, "mean");
    }
    if (!means.count("transferred") || !means.count("untrained")) {
      throw RunFolderError(e.path().string() + ": needs the rows transferred and untrained");
    }
    const std::string target = e.path().stem().string().substr(std::string("transfer_").size());
    r.transfer[target] = {means["transferred"], means["untrained"]};
  }
  return r;
}

std::vector<RunRecord> FindRuns(const std::vector<fs::path>& paths) {
  std::set<fs::path> dirs;
  for (const fs::path& p : paths) {
    if (!fs::exists(p)) throw RunFolderError(p.string() + ": no such run folder");
    auto consider = [&](const fs::path& d) {
      if (fs::exists(d / "config.yaml") && fs::exists(d / "log.csv")) dirs.insert(d);
    };
    consider(p);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        if (e.is_directory()) consider(e.path());
      }
    }
  }
  std::vector<RunRecord> runs;
  for (const fs::path& d : dirs) runs.push_back(ReadRun(d));
  return runs;
}

const std::vector<const RunRecord*>& ReportModel::Runs(const std::string& task,
                                                       const std::string& label) const {
  static const std::vector<const RunRecord*> none;
  const auto it = cells.find({task, label});
  return it == cells.end() ? none : it->second;
}

const ReportRow* ReportModel::RowFor(ReportRow::Ablation a) const {
  for (const ReportRow& row : rows) {
    if (row.ablation == a) return &row;
  }
  return nullptr;
}

ReportModel BuildModel(const std::vector<RunRecord>& runs, int64_t budget) {
  ReportModel m;
  m.run_count = runs.size();
  std::vector<const RunRecord*> by_task;
  int64_t max_steps = 0;
  for (const RunRecord& r : runs) {
    m.cells[{r.task, r.row.label}].push_back(&r);
    if (std::none_of(m.rows.begin(), m.rows.end(),
                     [&r](const ReportRow& row) { return row.label == r.row.label; })) {
      m.rows.push_back(r.row);
    }
    if (std::none_of(by_task.begin(), by_task.end(),
                     [&r](const RunRecord* o) { return o->task == r.task; })) {
      by_task.push_back(&r);
    }
    max_steps = std::max(max_steps, r.env_steps);
    m.wall_time += r.wall_time;
  }
  std::sort(m.rows.begin(), m.rows.end(), [](const ReportRow& a, const ReportRow& b) {
    return std::tie(a.order, a.label) < std::tie(b.order, b.label);
  });
  // Tasks by scenario (as registered: navigation, then predator-prey), team size, then label.
  std::sort(by_task.begin(), by_task.end(), [](const RunRecord* a, const RunRecord* b) {
    return std::tie(a->scenario_index, a->num_agents, a->task) <
           std::tie(b->scenario_index, b->num_agents, b->task);
  });
  for (const RunRecord* r : by_task) m.tasks.push_back(r->task);
  int next_color = 15;  // after the fixed rows' colours (FixedRows, ReportRowOf)
  for (ReportRow& row : m.rows) {
    if (row.color == 0) row.color = next_color++;
  }
  m.budget = budget > 0 ? budget : max_steps;
  return m;
}

std::string WriteReport(const std::vector<RunRecord>& runs, const ReportOptions& o) {
  fs::create_directories(o.out);
  const ReportModel m = BuildModel(runs, o.budget);
  std::ostringstream md;
  WriteHeader(md, m);
  WriteTable1(md, m);
  WriteLast5(md, m);
  WriteFileAtomically(o.out / "table1.md", CompactTable1(m));
  WriteAblation(md, m);
  if (Any(runs, [](const RunRecord& r) { return !r.rotation.empty(); })) WriteRotation(md, m);
  if (Any(runs, [](const RunRecord& r) { return !r.transfer.empty(); })) WriteTransfer(md, m);
  if (Any(runs, [](const RunRecord& r) { return r.latent_ratio >= 0; })) WriteLatent(md, m);
  WriteEveryRun(md, m);
  if (o.plots) md << WritePlots(m, o.out);
  WriteEpisodes(md, m, o.out);
  const std::string text = md.str();
  WriteFileAtomically(o.out / "report.md", text);
  return text;
}

}  // namespace rdh::nodes
