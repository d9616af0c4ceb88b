#include "nodes/analysis/report_plots.h"

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "nodes/base/files.h"
#include "nodes/base/stats.h"

namespace rdh::nodes {
namespace {

namespace fs = std::filesystem;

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
  int color = 1;
};

// gnuplot's own 8 line colours for indices 1-8; from 9 on they would repeat, so later rows get
// colours of their own (cycling past the list's end).
std::string LineColor(int color) {
  static const char* const kMore[] = {"#17becf", "#8c564b", "#bcbd22", "#e377c2",
                                      "#7f7f7f", "#1f3a93", "#ff7f0e", "#2ca02c"};
  if (color <= 8) return " lc " + std::to_string(color);
  return std::string(" lc rgb '") + kMore[(color - 9) % std::size(kMore)] + "'";
}

// One panel: a line per row with a +-1 std band over seeds.
void PlotPanel(std::ostream& gp, const std::string& title, const std::vector<Series>& series) {
  gp << "set title '" << title << "'\n";
  gp << "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const std::string lc = LineColor(series[i].color);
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

// The mean curve of each of `rows` on task `t` (those with runs there), written as data files.
std::vector<Series> SeriesFor(const ReportModel& m, const fs::path& data, const std::string& t,
                              const std::vector<const ReportRow*>& rows) {
  std::vector<Series> series;
  for (const ReportRow* row : rows) {
    const auto& rs = m.Runs(t, row->label);
    if (rs.empty()) continue;
    const MeanCurve c = AverageCurves(rs);
    const fs::path f = data / (t + "_" + row->label + ".dat");
    std::ostringstream d;
    d << "# env_steps mean std (" << rs.size() << " seeds)\n";
    for (size_t i = 0; i < c.steps.size(); ++i)
      d << c.steps[i] << " " << c.mean[i] << " " << c.std[i] << "\n";
    WriteFileAtomically(f, d.str());
    series.push_back({row->plot_label, f, row->color});
  }
  return series;
}

}  // namespace

std::string WritePlots(const ReportModel& m, const fs::path& out) {
  std::ostringstream md, gp;
  md << "\n## Learning curves\n\nMean test return over seeds, band ±1 std.\n\n";
  const fs::path data = out / "data";
  fs::create_directories(data);
  gp << "set terminal pngcairo size 900,560 enhanced font 'sans,10'\n"
        "set key bottom right\nset grid\nset xlabel 'env steps'\nset ylabel 'test return'\n";
  std::vector<const ReportRow*> all;
  for (const ReportRow& row : m.rows) all.push_back(&row);
  for (const std::string& t : m.tasks) {
    const fs::path png = out / ("curves_" + t + ".png");
    gp << "set output " << Quoted(png) << "\n" << KeyWhereCurvesAreNot(t);
    size_t seeds = 0;  // the most of any row
    for (const ReportRow& row : m.rows) seeds = std::max(seeds, m.Runs(t, row.label).size());
    PlotPanel(gp, t + " (" + std::to_string(seeds) + " seeds)", SeriesFor(m, data, t, all));
    gp << "unset output\n";
    md << "![" << t << "](curves_" << t << ".png)\n\n";
  }
  const ReportRow* hpn = m.RowFor(ReportRow::Ablation::kHpn);
  std::vector<const ReportRow*> ablation;
  for (const auto role :
       {ReportRow::Ablation::kComix, ReportRow::Ablation::kHpn, ReportRow::Ablation::kRdhNet}) {
    if (const ReportRow* row = m.RowFor(role)) ablation.push_back(row);
  }
  std::vector<std::string> ablation_tasks;
  for (const std::string& t : m.tasks) {
    if (hpn != nullptr && !m.Runs(t, hpn->label).empty()) ablation_tasks.push_back(t);
  }
  if (!ablation_tasks.empty()) {
    gp << "set terminal pngcairo size " << 560 * ablation_tasks.size()
       << ",460 enhanced font 'sans,10'\n";
    gp << "set output " << Quoted(out / "ablation.png") << "\n";
    gp << "set multiplot layout 1," << ablation_tasks.size()
       << " title 'Ablation: COMIX, COMIX+HPN (PI), RDHNet (PI+RI)'\n";
    for (const std::string& t : ablation_tasks) {
      gp << KeyWhereCurvesAreNot(t);
      PlotPanel(gp, t, SeriesFor(m, data, t, ablation));
    }
    gp << "unset multiplot\nunset output\n";
    md << "![ablation](ablation.png)\n";
  }
  for (const std::string& t : m.tasks) {
    std::vector<std::pair<std::string, fs::path>> panels;  // the first seed of each row
    for (const ReportRow& row : m.rows) {
      for (const RunRecord* r : m.Runs(t, row.label)) {
        if (!r->latent_points.empty()) {
          panels.emplace_back(row.plot_label, r->latent_points);
          break;
        }
      }
    }
    if (panels.empty()) continue;
    gp << "set terminal pngcairo size " << 420 * panels.size() << ",440 enhanced font 'sans,10'\n"
       << "set output " << Quoted(out / ("latent_" + t + ".png")) << "\n"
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
  const fs::path script = out / "plots.gp";
  WriteFileAtomically(script, gp.str());
  const std::string cmd = "gnuplot " + Quoted(script) + " 2>" + Quoted(out / "gnuplot.log");
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error("gnuplot failed on " + script.string() + " (see " +
                             (out / "gnuplot.log").string() + ")");
  }
  return md.str();
}

}  // namespace rdh::nodes
