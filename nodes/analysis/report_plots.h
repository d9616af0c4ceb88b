#pragma once
// The report's plots (gnuplot, PNG): each task's learning curves (a line per row, a +-1 std band
// over seeds), the ablation's curves side by side, and the latent-compactness scatter of each
// task that has one.
#include <filesystem>
#include <string>

#include "nodes/analysis/report.h"

namespace rdh::nodes {

// Writes the curves' data (out/data/<task>_<row>.dat), the script (out/plots.gp) and runs
// gnuplot on it; returns the report's "Learning curves" section. Throws std::runtime_error when
// gnuplot fails (its messages in out/gnuplot.log).
std::string WritePlots(const ReportModel& model, const std::filesystem::path& out);

}  // namespace rdh::nodes
