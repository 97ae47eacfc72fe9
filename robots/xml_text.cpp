#include "robots/xml_text.hpp"

#include <cstdio>
#include <stdexcept>

namespace armsight {
namespace {

std::string Hex(unsigned char byte) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "0x%02x", byte);
  return buf;
}

/// The length of the UTF-8 sequence at text[i], or 0 when it is not well-formed
/// (RFC 3629, section 4: the table of well-formed byte sequences).
std::size_t Utf8Length(const std::string& text, std::size_t i) {
  const auto at = [&](std::size_t k) -> unsigned {
    return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u;
  };
  const auto in = [](unsigned b, unsigned lo, unsigned hi) { return b >= lo && b <= hi; };
  const unsigned b0 = at(0);
  if (b0 < 0x80) return 1;
  if (in(b0, 0xC2, 0xDF)) return in(at(1), 0x80, 0xBF) ? 2 : 0;
  if (in(b0, 0xE0, 0xEF)) {
    const unsigned lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
    return in(at(1), lo, hi) && in(at(2), 0x80, 0xBF) ? 3 : 0;
  }
  if (in(b0, 0xF0, 0xF4)) {
    const unsigned lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
    return in(at(1), lo, hi) && in(at(2), 0x80, 0xBF) && in(at(3), 0x80, 0xBF) ? 4 : 0;
  }
  return 0;
}

}  // namespace

void CheckXmlText(const std::string& text, const std::string& prefix) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte == '\n') ++line;
    if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') {
      throw std::runtime_error(prefix + ":" + std::to_string(line) + ": control character " +
                               Hex(byte) + " (XML does not allow it)");
    }
    const std::size_t n = Utf8Length(text, i);
    if (n == 0) {
      throw std::runtime_error(prefix + ":" + std::to_string(line) + ": byte " + Hex(byte) +
                               " is not UTF-8 (armsight reads XML as UTF-8)");
    }
    i += n;
  }
}

}  // namespace armsight
