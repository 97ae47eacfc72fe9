// Fuzz entries for the robots library's readers: URDF text (with a fuzzed mesh it may refer
// to), mesh files read by assimp, DH tables, PCD clouds.
#include "fuzz_entries.hpp"
#include "scratch_dir.hpp"

#include "robots/dh.hpp"
#include "robots/kinematics.hpp"
#include "robots/mesh_io.hpp"
#include "robots/robot_checks.hpp"
#include "robots/surface_cloud.hpp"
#include "robots/urdf_loader.hpp"

namespace armsight::fuzz {
namespace {

void Mesh(const char* extension, const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteScratch(std::string("mesh/m.") + extension,
                                        std::string(reinterpret_cast<const char*>(data), size));
  const armsight::Mesh mesh = LoadMesh(path);
  Bounds(mesh);
  IsClosedAndConsistent(mesh);
}

}  // namespace

void Urdf(const std::uint8_t* data, std::size_t size) {
  const auto parts = SplitInput(data, size, 2);
  const std::string path = WriteScratch("urdf/robot.urdf", parts[0]);
  for (const char* name : {"urdf/m.stl", "urdf/m.obj", "urdf/m.dae"}) {
    if (parts[1].empty()) {
      RemoveScratch(name);
    } else {
      WriteScratch(name, parts[1]);
    }
  }
  const RobotModel robot = LoadRobot(path);
  CheckTrackable(robot);
  ForwardKinematics(robot, Eigen::VectorXd::Zero(robot.dof()));
}

void MeshStl(const std::uint8_t* data, std::size_t size) { Mesh("stl", data, size); }
void MeshObj(const std::uint8_t* data, std::size_t size) { Mesh("obj", data, size); }
void MeshDae(const std::uint8_t* data, std::size_t size) { Mesh("dae", data, size); }

void DhTable(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      WriteScratch("dh.yaml", std::string(reinterpret_cast<const char*>(data), size));
  const armsight::DhTable table = LoadDhTable(path);
  DhForwardKinematics(table, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(table.rows.size())));
}

void Pcd(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      WriteScratch("cloud.pcd", std::string(reinterpret_cast<const char*>(data), size));
  ReadPcd(path);
}

}  // namespace armsight::fuzz
