#pragma once
/// @file A finished sweep's outputs besides sweep.csv: one PNG per curve of the sweep file and
/// report.md (a table of mean ± std over seeds per axis combination, the plots, failed runs).

#include "harness/outputs/plot.hpp"
#include "harness/sweep/sweep_file.hpp"
#include "harness/sweep/sweep_csv.hpp"

#include <string>
#include <vector>

namespace armsight::harness {

/// The series of one curve: x = the axis values (or their index for a categorical axis), y = mean
/// and spread = std over the successful runs sharing x and group. Throws std::runtime_error
/// when `curve.y` is not a column of `table`.
std::vector<PlotSeries> CurveSeries(const SweepSpec& spec, const SweepCurve& curve,
                                    const SweepTable& table, PlotOptions* options);

/// Writes DIR/<curve.name>.png for every curve and DIR/report.md; returns the PNG paths.
std::vector<std::string> WriteSweepReport(const SweepSpec& spec, const SweepTable& table,
                                          const std::string& out_dir);

}  // namespace armsight::harness
