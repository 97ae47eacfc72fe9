#include "harness/sweep/sweep_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace armsight::harness {
namespace {

const char* const kContractKeys[] = {
    "frames",     "frames_tracked", "frames_dropped",    "joint_rms_deg",  "joint_max_deg",
    "tcp_rms_mm", "tcp_max_mm",     "tracker_ms_median", "tracker_ms_p95", "lost_events"};

bool IsNumericArray(const nlohmann::json& v) {
  if (!v.is_array() || v.empty()) return false;
  return std::all_of(v.begin(), v.end(),
                     [](const nlohmann::json& e) { return e.is_number() || e.is_null(); });
}

// Text columns: where the run ran (harness/pipeline/host_info.hpp).
const char* const kTextKeys[] = {"host", "cpu", "render_threads"};

bool IsTextKey(const std::string& key) {
  return std::find_if(std::begin(kTextKeys), std::end(kTextKeys),
                      [&](const char* k) { return key == k; }) != std::end(kTextKeys);
}

// Where the run ran is summary.json's provenance (host, cpu, threads): sweep.csv keeps the
// columns host, cpu, render_threads (as the keys were named before they moved there).
nlohmann::json WithWhereItRan(const nlohmann::json& summary) {
  const auto p = summary.is_object() ? summary.find("provenance") : summary.end();
  if (p == summary.end() || !p->is_object()) return summary;
  nlohmann::json s = summary;
  s.erase("provenance");
  for (const auto& [from, to] : {std::pair<const char*, const char*>{"host", "host"},
                                 {"cpu", "cpu"},
                                 {"threads", "render_threads"}}) {
    if (p->contains(from)) s[to] = p->at(from);
  }
  return s;
}

void AddColumns(const std::string& key, const nlohmann::json& v, std::vector<std::string>& out) {
  if (v.is_string() && IsTextKey(key)) {
    out.push_back(key);
  } else if (v.is_number() || v.is_boolean()) {
    out.push_back(key);
  } else if (IsNumericArray(v)) {
    for (size_t i = 1; i <= v.size(); ++i) out.push_back(key + "_" + std::to_string(i));
    if (key == "joint_rms_deg") out.push_back("joint_rms_deg_mean");
  }
}

std::string JsonCell(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return FormatNumber(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return "";
}

}  // namespace

int SweepTable::Column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

const std::string& SweepTable::Cell(size_t row, const std::string& name) const {
  static const std::string kEmpty;
  const int c = Column(name);
  return c < 0 ? kEmpty : rows.at(row).at(static_cast<size_t>(c));
}

std::string CsvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    const std::string& c = cells[i];
    if (c.find_first_of(",\"\n\r") == std::string::npos) {
      line += c;
    } else {
      line += '"';
      for (char ch : c) line += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      line += '"';
    }
  }
  return line + "\n";
}

SweepTable ReadCsv(const std::string& path, bool drop_unterminated_last_line) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("file not found: " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  SweepTable t;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  int line = 1, row_line = 1;
  size_t i = 0;
  const auto end_row = [&] {
    row.push_back(cell);
    cell.clear();
    if (t.header.empty()) {
      t.header = row;
    } else if (row.size() != t.header.size()) {
      throw std::runtime_error(path + ":" + std::to_string(row_line) + ": expected " +
                               std::to_string(t.header.size()) + " cells, got " +
                               std::to_string(row.size()));
    } else {
      t.rows.push_back(row);
    }
    row.clear();
    row_line = line;
  };
  for (; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        if (ch == '\n') ++line;
        cell += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (ch == '\n') {
      ++line;
      end_row();
    } else if (ch != '\r') {
      cell += ch;
    }
  }
  if (!cell.empty() || !row.empty() || quoted) {
    if (!drop_unterminated_last_line)
      throw std::runtime_error(path + ":" + std::to_string(row_line) + ": unterminated last line");
  }
  return t;
}

void WriteCsvAtomic(const std::string& path, const SweepTable& table) {
  std::string text = CsvLine(table.header);
  for (const auto& r : table.rows) text += CsvLine(r);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  // One write into a temporary file, fsync, rename: the table is the old one or the new one,
  // whole, whatever happens (a kill, a full disk, a file size limit).
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  const auto fail = [&](int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(err) +
                             " (it is left as it was)");
  };
  size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(n < 0 ? errno : ENOSPC);
    off += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) fail(errno);
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

std::vector<std::string> SummaryColumns(const nlohmann::json& raw) {
  const nlohmann::json summary = WithWhereItRan(raw);
  std::vector<std::string> out;
  if (!summary.is_object()) return out;
  for (const char* k : kContractKeys) {
    if (summary.contains(k)) AddColumns(k, summary.at(k), out);
  }
  // The sweep's own columns (id, seed, status) and run metadata are not summary columns.
  static const char* const kSkip[] = {
      "id", "seed", "status", "scored_joints", "slowdown", "joint_rms_deg_mean"};
  for (const auto& item : summary.items()) {  // nlohmann::json objects iterate in key order
    // A named copy, not a structured binding: C++17 lambdas cannot capture those (clang refuses).
    const std::string key = item.key();
    const nlohmann::json& v = item.value();
    if (std::find(std::begin(kContractKeys), std::end(kContractKeys), key) !=
        std::end(kContractKeys))
      continue;
    if (std::find_if(std::begin(kSkip), std::end(kSkip), [&](const char* s) { return key == s; }) !=
        std::end(kSkip))
      continue;
    AddColumns(key, v, out);
  }
  return out;
}

std::vector<std::string> SummaryCells(const nlohmann::json& raw,
                                      const std::vector<std::string>& columns) {
  const nlohmann::json summary = WithWhereItRan(raw);
  std::vector<std::string> cells;
  for (const auto& c : columns) {
    std::string cell;
    if (summary.is_object() && summary.contains(c)) {
      cell = JsonCell(summary.at(c));
    } else if (c == "joint_rms_deg_mean") {
      const auto it = summary.is_object() ? summary.find("joint_rms_deg") : summary.end();
      if (it != summary.end() && IsNumericArray(*it)) {
        double sum = 0;
        for (const auto& e : *it) sum += e.is_number() ? e.get<double>() : std::nan("");
        cell = FormatNumber(sum / static_cast<double>(it->size()));
      }
    } else {
      // key_N of an array.
      const size_t us = c.rfind('_');
      if (us != std::string::npos && us + 1 < c.size() && summary.is_object()) {
        const std::string key = c.substr(0, us);
        const std::string idx = c.substr(us + 1);
        if (std::all_of(idx.begin(), idx.end(), ::isdigit) && summary.contains(key) &&
            IsNumericArray(summary.at(key))) {
          const size_t n = std::stoul(idx);
          if (n >= 1 && n <= summary.at(key).size()) cell = JsonCell(summary.at(key)[n - 1]);
        }
      }
    }
    cells.push_back(cell);
  }
  return cells;
}

std::string FormatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof(buf), "%.0f", v);
  } else {
    std::snprintf(buf, sizeof(buf), "%.9g", v);
  }
  return buf;
}

double CellNumber(const std::string& cell) {
  if (cell.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return end && *end == '\0' ? v : std::nan("");
}

}  // namespace armsight::harness
