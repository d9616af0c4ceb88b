#include "nodes/analysis/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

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

std::string PaperText(const std::string& task, const std::string& alg) {
  const auto& t = PaperTable1();
  const auto row = t.find(task);
  if (row == t.end()) return "";
  const auto cell = row->second.find(alg);
  if (cell == row->second.end()) return "";
  return cell->second.std >= 0 ? Fixed(cell->second.mean) + " ± " + Fixed(cell->second.std)
                               : Fixed(cell->second.mean);
}

// Curves averaged over seeds at the evaluation points every seed has: steps, mean, std.
struct MeanCurve {
  std::vector<int64_t> steps;
  std::vector<double> mean, std;
};

MeanCurve AverageCurves(const std::vector<const RunRecord*>& runs) {
  std::map<int64_t, std::vector<double>> at;
  for (const RunRecord* r : runs) {
    for (const auto& [s, v] : r->curve) at[s].push_back(v);
  }
  MeanCurve c;
  for (const auto& [s, v] : at) {
    if (v.size() != runs.size()) continue;
    const auto [m, sd] = MeanAndStd(v);
    c.steps.push_back(s);
    c.mean.push_back(m);
    c.std.push_back(sd);
  }
  return c;
}

std::string Quoted(const fs::path& p) {
  std::string s = p.string(), out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

struct Series {
  std::string label;
  fs::path data;
  int color = 1;  // gnuplot line colour index, fixed per algorithm across plots
};

// One panel: a line per algorithm with a +-1 std band over seeds.
void PlotPanel(std::ostream& gp, const std::string& title, const std::vector<Series>& series) {
  gp << "set title '" << title << "'\n";
  gp << "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const std::string lc = " lc " + std::to_string(series[i].color);
    if (i) gp << ", \\\n     ";
    gp << Quoted(series[i].data)
       << " using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.18 noborder" << lc
       << " notitle, \\\n     " << Quoted(series[i].data) << " using 1:2 with lines lw 2" << lc
       << " title '" << series[i].label << "'";
  }
  gp << "\n";
}

// Predator-prey returns climb from 0 and navigation's from far below, so a learning curve's
// empty corner is the top left on one and the bottom right on the other: the key goes there.
std::string KeyWhereCurvesAreNot(const std::string& task) {
  return task.rfind("pp", 0) == 0 ? "set key top left\n" : "set key bottom right\n";
}

}  // namespace

std::string TaskLabel(const RunConfig& c) {
  std::string t =
      sim::FindScenario(c.env.scenario).task_prefix + std::to_string(c.env.params.num_agents);
  // Obstacles are part of predator-prey's task; in navigation they are a variant.
  if (c.env.scenario == "navigation" && c.env.params.num_obstacles > 0) {
    t += "_obst" + std::to_string(c.env.params.num_obstacles);
  }
  return t;
}

std::string AlgorithmLabel(const RunConfig& c) {
  const Algorithm a = c.learner.algorithm;
  const NetworkKind net = c.policy.network;
  if (a == Algorithm::kComix && net == NetworkKind::kRdhNet) {
    // The input other than the default is a row of its own (reproduce.sh rdhnet_<input>).
    const PolicySection defaults;
    if (c.policy.static_velocity == defaults.static_velocity &&
        c.policy.static_velocity_scale == defaults.static_velocity_scale) {
      return "RDHNet";
    }
    std::ostringstream label;
    label << "RDHNet (" << policy::StaticVelocityName(c.policy.static_velocity);
    if (c.policy.static_velocity_scale != 1.0) label << " x" << c.policy.static_velocity_scale;
    label << " vel.)";
    return label.str();
  }
  if (a == Algorithm::kComix && net == NetworkKind::kMlp) return "COMIX";
  if (a == Algorithm::kCovdn && net == NetworkKind::kMlp) return "COVDN";
  if (a == Algorithm::kComix && net == NetworkKind::kHpn) return "HPN";
  if (a == Algorithm::kFacmac) return "FACMAC";
  if (a == Algorithm::kMaddpg) return "MADDPG";
  if (a == Algorithm::kIddpg) return "IDDPG";
  return AlgorithmName(a) + "+" + std::string(NetworkKindName(net));
}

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
  r.algorithm = AlgorithmLabel(c);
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

std::vector<std::string> AlgorithmOrder(const std::vector<RunRecord>& runs) {
  const std::vector<std::string> known = {"RDHNet",
                                          "RDHNet (zero vel.)",
                                          "RDHNet (relative vel.)",
                                          "COMIX",
                                          "COVDN",
                                          "FACMAC",
                                          "MADDPG",
                                          "IDDPG",
                                          "HPN"};
  std::set<std::string> present;
  for (const RunRecord& r : runs) present.insert(r.algorithm);
  std::vector<std::string> out;
  for (const std::string& a : known) {
    if (present.count(a)) out.push_back(a);
  }
  for (const std::string& a : present) {
    if (std::find(known.begin(), known.end(), a) == known.end()) out.push_back(a);
  }
  return out;
}

std::string WriteReport(const std::vector<RunRecord>& runs, const ReportOptions& o) {
  fs::create_directories(o.out);
  std::vector<std::string> tasks;
  for (const char* t : {"cn3", "cn5", "cn7", "pp3", "pp6"}) {
    for (const RunRecord& r : runs) {
      if (r.task == t) {
        tasks.push_back(t);
        break;
      }
    }
  }
  for (const RunRecord& r : runs) {
    if (std::find(tasks.begin(), tasks.end(), r.task) == tasks.end()) tasks.push_back(r.task);
  }
  const std::vector<std::string> algs = AlgorithmOrder(runs);
  auto cell_runs = [&](const std::string& t, const std::string& a) {
    std::vector<const RunRecord*> out;
    for (const RunRecord& r : runs) {
      if (r.task == t && r.algorithm == a) out.push_back(&r);
    }
    return out;
  };
  auto finals = [](const std::vector<const RunRecord*>& rs) {
    std::vector<double> v;
    for (const RunRecord* r : rs) v.push_back(r->final_return);
    return v;
  };
  auto last5s = [](const std::vector<const RunRecord*>& rs) {
    std::vector<double> v;
    for (const RunRecord* r : rs) v.push_back(r->last5_return);
    return v;
  };

  std::ostringstream md;
  md << "# Table 1, reproduced\n\n";
  int64_t max_steps = 0;
  double wall = 0;
  for (const RunRecord& r : runs) {
    max_steps = std::max(max_steps, r.env_steps);
    wall += r.wall_time;
  }
  const int64_t budget = o.budget > 0 ? o.budget : max_steps;
  md << runs.size() << " runs, " << budget << " env steps each (the paper: 300k-2M per run); "
     << "total training wall time " << Fixed(wall / 60.0, 1) << " min (sum over runs).\n\n";
  md << "Final test return (the last evaluation of each run), mean ± std over seeds (divisor n, as "
        "np.std), "
        "beside the paper's Table 1 in parentheses.\n\n";
  md << "| task |";
  for (const auto& a : algs) md << " " << a << " |";
  md << "\n|---|";
  for (size_t i = 0; i < algs.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& t : tasks) {
    md << "| " << t << " |";
    for (const auto& a : algs) {
      const auto rs = cell_runs(t, a);
      std::string cell = MeanStdText(finals(rs));
      if (!rs.empty()) cell += " (n=" + std::to_string(rs.size()) + ")";
      const std::string paper = PaperText(t, a);
      if (!paper.empty())
        cell += (cell.empty() ? "" : "<br>") + std::string("(paper ") + paper + ")";
      md << " " << cell << " |";
    }
    md << "\n";
  }

  md << "\nMean of the last 5 tests of each run (the running mean the authors' learning curves "
        "plot; less noisy than one test of 10 episodes), mean ± std over seeds.\n\n";
  md << "| task |";
  for (const auto& a : algs) md << " " << a << " |";
  md << "\n|---|";
  for (size_t i = 0; i < algs.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& t : tasks) {
    md << "| " << t << " |";
    for (const auto& a : algs) md << " " << MeanStdText(last5s(cell_runs(t, a))) << " |";
    md << "\n";
  }

  // table1.md: the same final tests as the README shows them, one decimal, the best mean of each
  // task in bold and the paper's row under it (rounded once, from the unrounded mean and std).
  std::ostringstream compact;
  compact << "| task |";
  for (const auto& a : algs) compact << " " << a << " |";
  compact << "\n|---|";
  for (size_t i = 0; i < algs.size(); ++i) compact << "---|";
  compact << "\n";
  for (const auto& t : tasks) {
    std::string best;
    double best_mean = -1e300;
    for (const auto& a : algs) {
      const std::vector<double> v = finals(cell_runs(t, a));
      if (!v.empty() && MeanAndStd(v).mean > best_mean) best_mean = MeanAndStd(v).mean, best = a;
    }
    compact << "| " << t << " |";
    for (const auto& a : algs) {
      const std::vector<double> v = finals(cell_runs(t, a));
      std::string cell;
      if (!v.empty()) {
        const MeanStd m = MeanAndStd(v);
        cell = Fixed(m.mean, 1) + (v.size() > 1 ? " ± " + Fixed(m.std, 1) : "");
        if (a == best) cell = "**" + cell + "**";
      }
      compact << " " << cell << " |";
    }
    compact << "\n| " << t << ", paper |";
    for (const auto& a : algs) {
      const auto task = PaperTable1().find(t);
      const PaperCell* c = nullptr;
      if (task != PaperTable1().end() && task->second.count(a)) c = &task->second.at(a);
      compact << " "
              << (c == nullptr  ? std::string()
                  : c->std >= 0 ? Fixed(c->mean) + " ± " + Fixed(c->std)
                                : Fixed(c->mean))
              << " |";
    }
    compact << "\n";
  }
  WriteFileAtomically(o.out / "table1.md", compact.str());

  md << "\n## Ablation (paper Fig. 5): permutation invariance, then rotation invariance\n\n";
  md << "| task | COMIX | COMIX + HPN (PI only) | RDHNet (PI and RI) |\n|---|---|---|---|\n";
  for (const auto& t : tasks) {
    md << "| " << t << " |";
    for (const char* a : {"COMIX", "HPN", "RDHNet"})
      md << " " << MeanStdText(finals(cell_runs(t, a))) << " |";
    md << "\n";
  }

  bool any_rotation = false;
  for (const RunRecord& r : runs) any_rotation |= !r.rotation.empty();
  if (any_rotation) {
    md << "\n## Rotation generalisation (rdh_evaluate)\n\n"
          "Mean greedy return over the same evaluation episodes: as trained (world), on worlds "
          "turned by a random angle (rotated), with body-frame observations and a random heading "
          "per agent (body: no compass), and both; mean ± std over seeds. The last column is the "
          "change from world to rotated + body.\n\n";
    md << "| task | algorithm | world | rotated | body | rotated + body | change |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const auto& t : tasks) {
      for (const auto& a : algs) {
        const auto rs = cell_runs(t, a);
        std::map<std::string, std::vector<double>> by;
        std::vector<double> change;
        for (const RunRecord* r : rs) {
          if (r->rotation.empty()) continue;
          for (const auto& [k, v] : r->rotation) by[k].push_back(v);
          if (r->rotation.count("world") && r->rotation.count("rotated_body")) {
            change.push_back(r->rotation.at("rotated_body") - r->rotation.at("world"));
          }
        }
        if (by.empty()) continue;
        md << "| " << t << " | " << a << " |";
        for (const char* k : {"world", "rotated", "body", "rotated_body"})
          md << " " << MeanStdText(by[k]) << " |";
        md << " " << MeanStdText(change) << " |\n";
      }
    }
  }

  bool any_transfer = false;
  for (const RunRecord& r : runs) any_transfer |= !r.transfer.empty();
  if (any_transfer) {
    md << "\n## Zero-shot transfer (rdh_evaluate --task)\n\n"
          "Greedy return of a network trained on one task acting, unchanged, in another (the same "
          "evaluation episodes for each column), mean ± std over seeds: the trained network, the "
          "same network untrained, and a run of the same algorithm trained on the target itself "
          "(its rotation evaluation's as-trained condition; the mean of its last 5 tests where "
          "that is missing).\n\n";
    md << "| trained on | algorithm | acting in | transferred | untrained | trained on the target "
          "|\n"
          "|---|---|---|---|---|---|\n";
    for (const auto& t : tasks) {
      for (const auto& a : algs) {
        std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> by_target;
        for (const RunRecord* r : cell_runs(t, a)) {
          for (const auto& [target, v] : r->transfer) {
            by_target[target].first.push_back(v.first);
            by_target[target].second.push_back(v.second);
          }
        }
        for (const auto& [target, v] : by_target) {
          std::vector<double> native;
          for (const RunRecord* r : cell_runs(target, a)) {
            native.push_back(r->rotation.count("world") ? r->rotation.at("world")
                                                        : r->last5_return);
          }
          md << "| " << t << " | " << a << " | " << target << " | " << MeanStdText(v.first) << " | "
             << MeanStdText(v.second) << " | " << MeanStdText(native) << " |\n";
        }
      }
    }
  }

  std::vector<std::string> latent_tasks;
  for (const auto& t : tasks) {
    for (const RunRecord& r : runs) {
      if (r.task == t && r.latent_ratio >= 0) {
        latent_tasks.push_back(t);
        break;
      }
    }
  }
  if (!latent_tasks.empty()) {
    md << "\n## Latent compactness (rdh_evaluate --latent; the paper's appendix C)\n\n"
          "The representation the utility's head reads, for agent 0's observations of greedy "
          "episodes, each turned by 36 angles about the origin: the ratio of its spread over one "
          "observation's turns to its spread between the observations at one angle (root of the "
          "mean squared distances to the mean), mean ± std over seeds. 0 is a representation the "
          "turn does not move; about 1, one the turn moves as much as another observation "
          "would.\n\n"
          "| task | algorithm | ratio | seeds |\n|---|---|---|---|\n";
    for (const auto& t : latent_tasks) {
      for (const auto& a : algs) {
        std::vector<double> v;
        for (const RunRecord* r : cell_runs(t, a)) {
          if (r->latent_ratio >= 0) v.push_back(r->latent_ratio);
        }
        if (v.empty()) continue;
        const auto [m, sd] = MeanAndStd(v);
        char cell[96];
        std::snprintf(cell, sizeof cell, v.size() > 1 ? "%.3g ± %.2g" : "%.3g", m, sd);
        md << "| " << t << " | " << a << " | " << cell << " | " << v.size() << " |\n";
      }
    }
  }

  md << "\n## Every run\n\n| task | algorithm | seed | final test return | mean of last 5 tests | "
        "env steps | wall time [s] | folder |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : tasks) {
    for (const auto& a : algs) {
      for (const RunRecord* r : cell_runs(t, a)) {
        md << "| " << t << " | " << a << " | " << r->seed << " | " << Fixed(r->final_return)
           << " | " << Fixed(r->last5_return) << " | " << r->env_steps << " | "
           << Fixed(r->wall_time, 0) << " | "
           << (r->dir.parent_path().filename() / r->dir.filename()).string() << " |\n";
      }
    }
  }

  if (o.plots) {
    md << "\n## Learning curves\n\nMean test return over seeds, band ±1 std.\n\n";
    const fs::path data = o.out / "data";
    fs::create_directories(data);
    std::ostringstream gp;
    gp << "set terminal pngcairo size 900,560 enhanced font 'sans,10'\n"
          "set key bottom right\nset grid\nset xlabel 'env steps'\nset ylabel 'test return'\n";
    auto series_for = [&](const std::string& t, const std::vector<std::string>& which) {
      std::vector<Series> series;
      for (const auto& a : which) {
        const auto rs = cell_runs(t, a);
        if (rs.empty()) continue;
        const MeanCurve c = AverageCurves(rs);
        const fs::path f = data / (t + "_" + a + ".dat");
        std::ostringstream d;
        d << "# env_steps mean std (" << rs.size() << " seeds)\n";
        for (size_t i = 0; i < c.steps.size(); ++i)
          d << c.steps[i] << " " << c.mean[i] << " " << c.std[i] << "\n";
        WriteFileAtomically(f, d.str());
        const int color =
            static_cast<int>(std::find(algs.begin(), algs.end(), a) - algs.begin()) + 1;
        series.push_back({a == "HPN" ? "COMIX+HPN" : a, f, color});
      }
      return series;
    };
    for (const auto& t : tasks) {
      const fs::path png = o.out / ("curves_" + t + ".png");
      gp << "set output " << Quoted(png) << "\n" << KeyWhereCurvesAreNot(t);
      PlotPanel(gp, t + " (" + std::to_string(cell_runs(t, algs.front()).size()) + " seeds)",
                series_for(t, algs));
      gp << "unset output\n";
      md << "![" << t << "](curves_" << t << ".png)\n\n";
    }
    std::vector<std::string> ablation_tasks;
    for (const auto& t : tasks) {
      if (!cell_runs(t, "HPN").empty()) ablation_tasks.push_back(t);
    }
    if (!ablation_tasks.empty()) {
      gp << "set terminal pngcairo size " << 560 * ablation_tasks.size()
         << ",460 enhanced font 'sans,10'\n";
      gp << "set output " << Quoted(o.out / "ablation.png") << "\n";
      gp << "set multiplot layout 1," << ablation_tasks.size()
         << " title 'Ablation: COMIX, COMIX+HPN (PI), RDHNet (PI+RI)'\n";
      for (const auto& t : ablation_tasks) {
        gp << KeyWhereCurvesAreNot(t);
        PlotPanel(gp, t, series_for(t, {"COMIX", "HPN", "RDHNet"}));
      }
      gp << "unset multiplot\nunset output\n";
      md << "![ablation](ablation.png)\n";
    }
    for (const auto& t : latent_tasks) {
      std::vector<std::pair<std::string, fs::path>> panels;  // the first seed of each algorithm
      for (const auto& a : algs) {
        for (const RunRecord* r : cell_runs(t, a)) {
          if (!r->latent_points.empty()) {
            panels.emplace_back(a == "HPN" ? "COMIX+HPN" : a, r->latent_points);
            break;
          }
        }
      }
      if (panels.empty()) continue;
      gp << "set terminal pngcairo size " << 420 * panels.size() << ",440 enhanced font 'sans,10'\n"
         << "set output " << Quoted(o.out / ("latent_" + t + ".png")) << "\n"
         << "set multiplot layout 1," << panels.size() << " title '" << t
         << ": input of the head for 20 observations x 36 turns of the world, first two principal "
            "components (colour: observation)'\n"
         << "unset key\nset palette rgbformulae 33,13,10\nunset colorbox\n"
            "set xlabel 'PC 1'\nset ylabel 'PC 2'\n";
      for (const auto& [label, file] : panels) {
        gp << "set title " << Quoted(label) << "\nplot " << Quoted(file)
           << " using 3:4:1 with points pt 7 ps 0.7 lc palette\n";
      }
      gp << "unset multiplot\nunset output\nset key bottom right\nunset title\n"
            "set xlabel 'env steps'\nset ylabel 'test return'\n";
      md << "\n![latent " << t << "](latent_" << t << ".png)\n";
    }
    const fs::path script = o.out / "plots.gp";
    WriteFileAtomically(script, gp.str());
    const std::string cmd = "gnuplot " + Quoted(script) + " 2>" + Quoted(o.out / "gnuplot.log");
    if (std::system(cmd.c_str()) != 0) {
      throw std::runtime_error("gnuplot failed on " + script.string() + " (see " +
                               (o.out / "gnuplot.log").string() + ")");
    }
  }
  // One drawn episode per task, of a typical run: among RDHNet's runs with one (else the first
  // algorithm's), the median by final test return (the lower one of an even count), so neither
  // the best seed nor one that never learnt stands for the task.
  std::vector<const RunRecord*> episodes;
  for (const auto& t : tasks) {
    std::vector<const RunRecord*> drawn;
    for (const RunRecord& r : runs) {
      if (r.task == t && !r.episode_svg.empty()) drawn.push_back(&r);
    }
    if (drawn.empty()) continue;
    const auto rdhnet = [](const RunRecord* r) { return r->algorithm == "RDHNet"; };
    const std::string alg = std::any_of(drawn.begin(), drawn.end(), rdhnet)
                                ? std::string("RDHNet")
                                : drawn.front()->algorithm;
    std::erase_if(drawn, [&alg](const RunRecord* r) { return r->algorithm != alg; });
    std::sort(drawn.begin(), drawn.end(), [](const RunRecord* a, const RunRecord* b) {
      return std::pair(a->final_return, a->seed) < std::pair(b->final_return, b->seed);
    });
    episodes.push_back(drawn[(drawn.size() - 1) / 2]);
  }
  if (!episodes.empty()) {
    fs::create_directories(o.out);
    md << "\n## Rendered episodes (rdh_render)\n\nOne greedy evaluation episode per task of a "
          "trained run (RDHNet's median seed by final test return, where RDHNet has one drawn), "
          "as an animated SVG (open it in a browser).\n\n";
    for (const RunRecord* r : episodes) {
      // A run folder under the report's links its own file; any other is copied beside the
      // report, so that the report folder stands on its own.
      const fs::path rel =
          fs::weakly_canonical(r->episode_svg).lexically_relative(fs::weakly_canonical(o.out));
      std::string name = rel.generic_string();
      if (rel.empty() || *rel.begin() == "..") {
        name = "episode_" + r->task + ".svg";
        fs::copy_file(r->episode_svg, o.out / name, fs::copy_options::overwrite_existing);
      }
      md << "![" << r->task << " " << r->algorithm << " seed " << r->seed << ", final test "
         << Fixed(r->final_return) << "](" << name << ")\n\n";
    }
  }
  const std::string text = md.str();
  WriteFileAtomically(o.out / "report.md", text);
  return text;
}

}  // namespace rdh::nodes
