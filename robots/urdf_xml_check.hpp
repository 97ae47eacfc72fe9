// The first pass over a URDF's text (tinyxml): malformed XML, unsupported joint types and
// attributes that are not finite numbers, each named with its file and line, and the lines of
// the elements that later checks name (urdfdom keeps none). Internal to robots/urdf_loader.cpp.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace armsight::urdf_xml {

/// Throws std::runtime_error "source:line: what" (no ":line" when line <= 0).
[[noreturn]] void Fail(const std::string& source, int line, const std::string& what);

/// Line numbers of the elements that later checks need to name, from a tinyxml pass over the
/// text (urdfdom keeps none).
struct SourceMap {
  std::map<std::string, int> joint_line;
  std::map<std::string, int> joint_order;  // document order
  std::map<std::string, int> link_line;
  // Per link, the <mesh> elements of <visual> then <collision>, in document order.
  std::map<std::string, std::vector<int>> visual_mesh_lines, collision_mesh_lines;
};

/// Checks the XML of a URDF named `source` and maps its elements' lines; throws on the first
/// problem, naming its line.
SourceMap ValidateXml(const std::string& xml, const std::string& source);

}  // namespace armsight::urdf_xml
