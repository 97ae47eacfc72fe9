// What assimp 5.2's COLLADA reader trusts without checking, checked before it reads a file:
// fuzzing (fuzz/ mesh_dae) found inputs on which it loops for minutes, allocates gigabytes or
// reads through a null pointer. Internal to robots/mesh_io.cpp.
#pragma once

#include <string>

namespace armsight::collada {

/// Throws std::runtime_error "cannot read mesh PATH[:LINE]: what" on the first problem:
///   - bytes that are not UTF-8 or that XML 1.0 does not allow (robots/xml_text.hpp);
///   - malformed XML, or a root element other than <COLLADA>;
///   - a "#id" reference (`source`, `url`, `target`) that names no element of the file;
///   - a number list (<p>, <vcount>, <v>, <float_array>, <int_array>) holding anything else;
///   - a <float_array>/<int_array> whose `count` attribute is missing or is not the number of
///     values it holds;
///   - a primitive element (<triangles>, <polylist>, ...) with a count but no <p>;
///   - an <accessor> whose count, stride and offset reach past its array, or whose stride is
///     smaller than its number of <param>s.
void Check(const std::string& path);

}  // namespace armsight::collada
