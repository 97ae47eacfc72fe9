#include "sim/render/scene.hpp"

namespace armsight::sim {

void Scene::AddRobot(const RobotModel& robot, float albedo) {
  for (size_t i = 0; i < robot.links.size(); ++i) {
    if (robot.links[i].visual.empty()) continue;
    SceneObject o;
    o.name = robot.links[i].name;
    o.label = static_cast<std::uint16_t>(kFirstLinkLabel + i);
    o.mesh = std::make_shared<const Mesh>(robot.links[i].visual);
    o.albedo = albedo;
    objects.push_back(std::move(o));
  }
}

void Scene::SetRobotPoses(
    const RobotModel& robot,
    const std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>>& T_base_link,
    const Eigen::Isometry3d& T_world_base) {
  for (auto& o : objects) {
    if (o.label < kFirstLinkLabel || o.label >= kFirstObstacleLabel) continue;
    const size_t link = o.label - kFirstLinkLabel;
    if (link < robot.links.size()) o.T_world_object = T_world_base * T_base_link[link];
  }
}

const SceneObject* Scene::FindLabel(std::uint16_t label) const {
  for (const auto& o : objects) {
    if (o.label == label) return &o;
  }
  return nullptr;
}

std::string Scene::LabelName(std::uint16_t label) const {
  if (label == kNoLabel) return "nothing";
  const SceneObject* o = FindLabel(label);
  return o ? o->name : "?";
}

size_t Scene::TriangleCount() const {
  size_t n = 0;
  for (const auto& o : objects) n += o.mesh ? o.mesh->triangles.size() : 0;
  return n;
}

}  // namespace armsight::sim
