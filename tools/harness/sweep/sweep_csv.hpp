#pragma once
/// @file sweep.csv as data: a header and rows of text cells (RFC 4180 quoting), the summary.json
/// -> row mapping (arrays expanded `key_1..key_n`, derived `joint_rms_deg_mean`), and atomic I/O.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace armsight::harness {

struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header

  /// The column index of `name`, or -1.
  int Column(const std::string& name) const;
  /// The cell of row `row` in column `name` ("" when there is no such column).
  const std::string& Cell(size_t row, const std::string& name) const;
};

/// One CSV line with its trailing newline; cells holding a comma, quote or newline are quoted.
std::string CsvLine(const std::vector<std::string>& cells);

/// Reads a CSV file. A last line without its newline (a write cut short) is dropped when
/// `drop_unterminated_last_line`; otherwise it is an error. Throws std::runtime_error naming the
/// file (and line) for a missing file or a row whose length differs from the header's.
SweepTable ReadCsv(const std::string& path, bool drop_unterminated_last_line = false);

/// Writes the table to `path` through a temporary file and rename(), so readers (and a kill -9)
/// see either the old file or the new one, never a part.
void WriteCsvAtomic(const std::string& path, const SweepTable& table);

/// The summary columns of a run's summary.json: the contract keys first (frames, frames_tracked,
/// frames_dropped, joint_rms_deg, joint_max_deg, tcp_rms_mm, tcp_max_mm, tracker_ms_median,
/// tracker_ms_p95, lost_events), then any other numeric or boolean key in name order; arrays of
/// numbers expand to key_1..key_n; after joint_rms_deg_n comes the derived joint_rms_deg_mean.
/// Strings and nested objects are skipped, but for where the run ran: provenance's host, cpu
/// and threads, as the text columns host, cpu and render_threads.
std::vector<std::string> SummaryColumns(const nlohmann::json& summary);

/// The cells of `summary` for `columns` ("" for a column the summary lacks).
std::vector<std::string> SummaryCells(const nlohmann::json& summary,
                                      const std::vector<std::string>& columns);

/// A number as sweep.csv writes it: integers as integers, others with 9 significant digits.
std::string FormatNumber(double v);

/// A cell as a number: NaN for "" or text that is not a number.
double CellNumber(const std::string& cell);

}  // namespace armsight::harness
