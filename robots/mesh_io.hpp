#pragma once
/// @file Reading meshes with assimp (STL, OBJ, COLLADA .dae, PLY, ...) and writing STL/OBJ.

#include "robots/mesh.hpp"

#include <string>

namespace armsight {

/// Loads every triangle of the file into one mesh, with the file's node transforms applied and
/// units as authored (a COLLADA `<unit>` is honoured; its up axis is not: URDF meshes are
/// authored in the link frame, as RViz and Gazebo read them). Throws std::runtime_error naming
/// the file when it is missing, unreadable, holds no triangles or a vertex that is not finite.
Mesh LoadMesh(const std::string& path);

/// Writes binary STL (the header names armsight). Throws on I/O failure.
void WriteStl(const Mesh& mesh, const std::string& path);

/// Writes Wavefront OBJ (vertices and faces only). Throws on I/O failure.
void WriteObj(const Mesh& mesh, const std::string& path);

}  // namespace armsight
