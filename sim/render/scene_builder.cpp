#include "sim/render/scene_builder.hpp"

namespace armsight::sim {

Scene BuildScene(const RobotModel& robot, const Environment& env, float robot_albedo,
                 float table_albedo, float object_albedo) {
  Scene scene;
  scene.AddRobot(robot, robot_albedo);
  if (env.table.enabled) {
    SceneObject table;
    table.name = Environment::kTableName;
    table.label = kTableLabel;
    table.mesh = std::make_shared<const Mesh>(ShapeMesh(env.table.shape()));
    table.albedo = table_albedo;
    table.T_world_object = env.table.T_world_table();
    scene.objects.push_back(table);
  }
  for (int k = 0; k < env.ObjectCount(); ++k) {
    const PlacedObject placed = env.ObjectAt(k, 0.0);
    SceneObject o;
    o.name = placed.name;
    o.label = static_cast<std::uint16_t>(kFirstObstacleLabel + k);
    o.mesh = std::make_shared<const Mesh>(ShapeMesh(placed.shape));
    o.albedo = object_albedo;
    o.T_world_object = placed.T_world_object;
    scene.objects.push_back(o);
  }
  return scene;
}

void PoseScene(Scene& scene, const RobotModel& robot, const LinkPoses& T_world_link,
               const Environment& env, double t) {
  scene.SetRobotPoses(robot, T_world_link);
  for (auto& o : scene.objects) {
    if (o.label < kFirstObstacleLabel) continue;
    const int k = o.label - kFirstObstacleLabel;
    if (k < env.ObjectCount()) o.T_world_object = env.ObjectAt(k, t).T_world_object;
  }
}

}  // namespace armsight::sim
