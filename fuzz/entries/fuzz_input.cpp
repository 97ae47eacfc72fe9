#include "fuzz_entries.hpp"

#include <new>
#include <optional>
#include <stdexcept>
#include <typeinfo>
#include <variant>

namespace armsight::fuzz {

std::vector<std::string> SplitInput(const std::uint8_t* data, std::size_t size,
                                    std::size_t max_parts) {
  std::vector<std::string> parts(max_parts);
  std::size_t part = 0;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0 && part + 1 < max_parts) {
      ++part;
    } else {
      parts[part].push_back(static_cast<char>(data[i]));
    }
  }
  // Exact-size buffers, so that AddressSanitizer sees a read past a part's end (push_back's
  // spare capacity hid tinyxml's over-read in all but a few runs).
  for (std::string& p : parts) p.shrink_to_fit();
  return parts;
}

std::string UnclearReason(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e)) return "a bare allocation failure (std::bad_alloc)";
  if (dynamic_cast<const std::length_error*>(&e)) return "a bare std::length_error";
  if (dynamic_cast<const std::bad_optional_access*>(&e) ||
      dynamic_cast<const std::bad_variant_access*>(&e) || dynamic_cast<const std::bad_cast*>(&e)) {
    return std::string("an internal error (") + typeid(e).name() + ")";
  }
  const std::string what = e.what();
  if (what.empty()) return "an empty message";
  // Messages of the standard library and yaml-cpp that name no key or file.
  // yaml-cpp's own messages start "yaml-cpp: error at line L, column C: ..." and name no file.
  for (const char* internal :
       {"vector::", "basic_string", "map::at", "_M_", "stoi", "stol", "stoul", "stod", "stof",
        "bad conversion", "bad_function_call", "std::", "yaml-cpp:"}) {
    if (what.rfind(internal, 0) == 0) return "a library-internal message";
  }
  return "";
}

bool IsClearError(const std::exception& e) { return UnclearReason(e).empty(); }

}  // namespace armsight::fuzz
