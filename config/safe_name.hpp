#pragma once
/// @file Names that become file or folder names (cameras, links, curves, sweep labels): one path
/// component of letters, digits, '_', '-', '.', not "." or "..", at most 100 characters. A name
/// from a scenario can then never write outside the output folder.

#include <string>

namespace armsight::config {

inline bool IsSafeName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name == "." || name == "..") return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

/// `name` for a message: quoted, control and non-ASCII bytes as \xNN.
inline std::string QuotedName(const std::string& name) {
  static const char* const kHex = "0123456789abcdef";
  std::string s = "'";
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c >= 0x7f) {
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    } else {
      s += ch;
    }
  }
  return s + "'";
}

/// The message for a name that is not safe (without the key), e.g.
/// "expected a name of letters, digits, '_', '-', '.', got '../x'".
inline std::string UnsafeNameMessage(const std::string& name) {
  return "expected a name of letters, digits, '_', '-', '.' (at most 100, not '.' or '..'), got " +
         QuotedName(name);
}

}  // namespace armsight::config
