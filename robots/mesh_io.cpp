#include "robots/mesh_io.hpp"

#include "robots/collada_check.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace armsight {
namespace {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

void CollectNode(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& T_parent,
                 Mesh& out) {
  const Eigen::Matrix4d T = T_parent * ToEigen(node->mTransformation);
  const size_t first_triangle = out.triangles.size();
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    if (node->mMeshes[k] >= scene->mNumMeshes)
      throw std::runtime_error("a node refers to a mesh that does not exist");
    const aiMesh* am = scene->mMeshes[node->mMeshes[k]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        std::ostringstream msg;
        msg << "vertex " << out.vertices.size() << " is not finite (" << p.x << ' ' << p.y << ' '
            << p.z << ")";
        throw std::runtime_error(msg.str());
      }
      out.vertices.push_back((T * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (unsigned i = 0; i < 3; ++i) {
        if (face.mIndices[i] >= am->mNumVertices)
          throw std::runtime_error("a face refers to a vertex that does not exist");
      }
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                 offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  // A mirroring node transform flips orientation; keep the triangles outward.
  if (T.topLeftCorner<3, 3>().determinant() < 0) {
    for (size_t i = first_triangle; i < out.triangles.size(); ++i) {
      std::swap(out.triangles[i][1], out.triangles[i][2]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) CollectNode(scene, node->mChildren[c], T, out);
}

bool IsCollada(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".dae";
}

}  // namespace

Mesh LoadMesh(const std::string& path) {
  if (!std::filesystem::exists(path)) { throw std::runtime_error("mesh file not found: " + path); }
  if (IsCollada(path)) collada::Check(path);
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Drop normals, colours and texture coordinates so that JoinIdenticalVertices merges by
  // position only and the mesh's connectivity (closedness) survives.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_RemoveComponent | aiProcess_Triangulate |
                                  aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error("cannot read mesh " + path + ": " + importer.GetErrorString());
  }
  Mesh mesh;
  try {
    CollectNode(scene, scene->mRootNode, Eigen::Matrix4d::Identity(), mesh);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("mesh " + path + ": " + e.what());
  }
  if (mesh.triangles.empty()) throw std::runtime_error("mesh " + path + " has no triangles");
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      std::ostringstream msg;
      msg << "mesh " << path << ": vertex " << i << " is not finite after the node transforms";
      throw std::runtime_error(msg.str());
    }
  }
  return mesh;
}

void WriteStl(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  char header[80] = {};
  std::strncpy(header, "binary STL written by armsight", sizeof(header) - 1);
  out.write(header, sizeof(header));
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof(count));
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    float rec[12];
    const Eigen::Vector3f n = TriangleNormal(mesh, i).cast<float>();
    std::memcpy(rec, n.data(), 3 * sizeof(float));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f v = mesh.vertices[mesh.triangles[i][k]].cast<float>();
      std::memcpy(rec + 3 + 3 * k, v.data(), 3 * sizeof(float));
    }
    out.write(reinterpret_cast<const char*>(rec), sizeof(rec));
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), sizeof(attr));
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

void WriteObj(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "# written by armsight\n" << std::setprecision(9);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) {
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace armsight
