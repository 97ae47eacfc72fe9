#include "harness/scenario/joint_args.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace armsight::harness {
namespace {
bool IsPrismatic(const RobotModel& model, int i) {
  return model.joints[model.q_joints[i]].type == JointType::kPrismatic;
}
std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  const size_t e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}
}  // namespace

Eigen::VectorXd ParseJointValues(const std::string& text, const RobotModel& model,
                                 const std::string& flag) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) items.push_back(Trim(item));
  if (!text.empty() && text.back() == ',') items.push_back("");
  if (static_cast<int>(items.size()) != model.dof()) {
    throw std::invalid_argument(flag + ": expected " + std::to_string(model.dof()) +
                                " comma-separated joint values (degrees), got " +
                                std::to_string(items.size()));
  }
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(items[i], &used);
    } catch (const std::exception&) { used = 0; }
    if (used == 0 || used != items[i].size() || !std::isfinite(v)) {
      throw std::invalid_argument(flag + ": value " + std::to_string(i + 1) + " ('" + items[i] +
                                  "') is not a number");
    }
    if (std::abs(v) >
        1e6) {  // degrees or mm: anything larger is a typo (and overflows when converted)
      throw std::invalid_argument(flag + ": value " + std::to_string(i + 1) + " ('" + items[i] +
                                  "') is out of range (at most 1000000 in magnitude)");
    }
    q[i] = IsPrismatic(model, i) ? v * 1e-3 : v * M_PI / 180.0;
  }
  return q;
}

std::vector<std::string> LimitWarnings(const RobotModel& model, const Eigen::VectorXd& q) {
  std::vector<std::string> warnings;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[model.q_joints[i]];
    if (j.type == JointType::kContinuous || (q[i] >= j.lower && q[i] <= j.upper)) continue;
    const double s = IsPrismatic(model, i) ? 1e3 : 180.0 / M_PI;
    const char* unit = IsPrismatic(model, i) ? " mm" : " deg";
    std::ostringstream w;
    w << j.name << " = " << q[i] * s << unit << " is outside its limits [" << j.lower * s << ", "
      << j.upper * s << "]" << unit;
    warnings.push_back(w.str());
  }
  return warnings;
}

}  // namespace armsight::harness
