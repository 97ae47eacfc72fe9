#include "harness/outputs/fk_json.hpp"

namespace armsight::harness {

nlohmann::ordered_json FkJson(const RobotModel& model, const LinkPoses& poses) {
  nlohmann::ordered_json frames = nlohmann::ordered_json::object();
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Eigen::Vector3d p = poses[i].translation();
    Eigen::Quaterniond r(poses[i].linear());
    r.normalize();
    if (r.w() < 0) r.coeffs() *= -1;  // one sign per rotation, so outputs compare textually
    auto clean = [](double v) { return std::abs(v) < 1e-15 ? 0.0 : v; };
    frames[model.links[i].name] = {
        {"position_m", {clean(p.x()), clean(p.y()), clean(p.z())}},
        {"quaternion_wxyz", {clean(r.w()), clean(r.x()), clean(r.y()), clean(r.z())}}};
  }
  return {{"frames", frames}};
}

}  // namespace armsight::harness
