#pragma once
/// @file Ground truth that comes with a recording: `truth.csv` as `armsight render` writes it
/// (frame, camera, t, q_true_1..n in degrees; one row per camera and frame).

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>

namespace armsight::harness {

class TruthCsv {
 public:
  /// Reads the rows of `camera` (empty: the first camera named in the file). Throws
  /// std::runtime_error naming the file and line for a malformed row or a joint count other
  /// than `dof`.
  static TruthCsv Load(const std::string& path, int dof, const std::string& camera = "");
  /// rad, the truth at `frame`; nullopt when the file has no row for it.
  std::optional<Eigen::VectorXd> At(long frame) const;
  size_t size() const { return rows_.size(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<long, Eigen::VectorXd> rows_;
};

}  // namespace armsight::harness
