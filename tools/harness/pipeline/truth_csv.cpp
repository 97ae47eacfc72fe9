#include "harness/pipeline/truth_csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace armsight::harness {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

TruthCsv TruthCsv::Load(const std::string& path, int dof, const std::string& camera) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot read ground truth");
  TruthCsv t;
  t.path_ = path;
  std::string line;
  if (!std::getline(f, line)) throw std::runtime_error(path + ": empty");
  const std::vector<std::string> header = SplitCsv(line);
  if (header.size() < 3 || header[0] != "frame" || header[1] != "camera" || header[2] != "t") {
    throw std::runtime_error(path + ":1: expected the header 'frame,camera,t,q_true_1,...'");
  }
  const int joints = static_cast<int>(header.size()) - 3;
  if (joints != dof) {
    throw std::runtime_error(path + ":1: the ground truth has " + std::to_string(joints) +
                             " joint(s), the robot " + std::to_string(dof));
  }
  std::string which = camera;
  for (int n = 2; std::getline(f, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != header.size()) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected " +
                               std::to_string(header.size()) + " values, got " +
                               std::to_string(cells.size()));
    }
    if (which.empty()) which = cells[1];
    if (cells[1] != which) continue;
    try {
      const long frame = std::stol(cells[0]);
      Eigen::VectorXd q(dof);
      for (int j = 0; j < dof; ++j) q[j] = std::stod(cells[3 + j]) * M_PI / 180.0;
      if (!q.allFinite()) throw std::invalid_argument("not finite");
      t.rows_[frame] = q;
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": malformed row '" + line + "'");
    }
  }
  return t;
}

std::optional<Eigen::VectorXd> TruthCsv::At(long frame) const {
  const auto it = rows_.find(frame);
  if (it == rows_.end()) return std::nullopt;
  return it->second;
}

}  // namespace armsight::harness
