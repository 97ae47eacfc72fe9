// The bytes of an XML document, checked before tinyxml (and urdfdom, which uses it) parses
// them: tinyxml 2.6 trusts a UTF-8 lead byte's length and can step past the end of the text
// (found by fuzz/ urdf), and XML 1.0 allows no control characters but tab, LF and CR.
#pragma once

#include <string>

namespace armsight {

/// Throws std::runtime_error "PREFIX:LINE: what" at the first byte that is not well-formed
/// UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF) or is a control
/// character that XML 1.0 forbids (section 2.2). PREFIX names the file ("cannot read mesh m.dae").
void CheckXmlText(const std::string& text, const std::string& prefix);

}  // namespace armsight
