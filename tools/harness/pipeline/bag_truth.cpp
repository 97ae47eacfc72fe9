#include "harness/pipeline/bag_truth.hpp"

#include "bags/bag_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace armsight::harness {

std::optional<BagJointTruth> BagJointTruth::Load(const bags::BagReader& reader,
                                                 const std::string& topic,
                                                 const RobotModel& robot) {
  if (!reader.Find(topic)) return std::nullopt;
  const std::string& bag = reader.path();
  const std::vector<bags::JointStateSample> samples = reader.JointStates(topic);
  BagJointTruth t;
  t.bag_ = bag;
  t.topic_ = topic;
  std::vector<std::pair<double, Eigen::VectorXd>> rows;
  for (size_t m = 0; m < samples.size(); ++m) {
    const bags::JointStateSample& s = samples[m];
    std::map<std::string, double> by_name;
    for (size_t k = 0; k < s.names.size(); ++k) by_name[s.names[k]] = s.positions[k];
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      const auto it = by_name.find(robot.JointName(i));
      if (it == by_name.end()) {
        std::string names;
        for (const auto& n : s.names) names += (names.empty() ? "" : ", ") + n;
        throw std::runtime_error("bag " + bag + ": " + topic + " message " + std::to_string(m) +
                                 " has no joint '" + robot.JointName(i) +
                                 "' of the robot (its joints: " + (names.empty() ? "none" : names) +
                                 ")");
      }
      if (!std::isfinite(it->second)) {
        throw std::runtime_error("bag " + bag + ": " + topic + " message " + std::to_string(m) +
                                 ": joint '" + it->first + "' is not finite");
      }
      q[i] = it->second;
    }
    rows.emplace_back(s.stamp, q);
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [stamp, q] : rows) {
    t.stamps_.push_back(stamp);
    t.q_.push_back(std::move(q));
  }
  return t;
}

std::optional<Eigen::VectorXd> BagJointTruth::At(double t, double max_gap_s) const {
  if (stamps_.empty()) return std::nullopt;
  const auto it = std::lower_bound(stamps_.begin(), stamps_.end(), t);
  const size_t hi = static_cast<size_t>(it - stamps_.begin());
  // A message at t itself (armsight's bags stamp the joints with the frames' stamps).
  for (size_t k : {hi, hi - 1}) {
    if (k < stamps_.size() && std::abs(stamps_[k] - t) <= 1e-6) return q_[k];
  }
  if (hi == 0 || hi == stamps_.size()) return std::nullopt;
  const double t0 = stamps_[hi - 1], t1 = stamps_[hi];
  if (t - t0 > max_gap_s || t1 - t > max_gap_s) return std::nullopt;
  const double a = (t - t0) / (t1 - t0);
  return ((1 - a) * q_[hi - 1] + a * q_[hi]).eval();
}

std::optional<std::vector<int>> BagScoredJoints(const bags::BagReader& reader, int dof) {
  const std::string& bag = reader.path();
  const std::vector<std::string> info = reader.Strings(bags::kInfoTopic);
  if (info.empty()) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(info.front());
    if (!j.contains("scored_joints")) return std::nullopt;
    std::vector<int> scored;
    for (const auto& v : j.at("scored_joints")) {
      const int k = v.get<int>();
      if (k < 1 || k > dof)
        throw std::runtime_error("joint " + std::to_string(k) + " is not in 1.." +
                                 std::to_string(dof));
      scored.push_back(k - 1);
    }
    return scored;
  } catch (const std::exception& e) {
    throw std::runtime_error("bag " + bag + ": " + bags::kInfoTopic +
                             ": scored_joints: " + e.what());
  }
}

}  // namespace armsight::harness
