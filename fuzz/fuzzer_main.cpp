// One libFuzzer target: the entry named ARMSIGHT_FUZZ_TARGET (fuzz/entries/fuzz_entries.hpp).
// A rejection with a clear std::exception is fine; an unclear one (a bare std::bad_alloc, a
// library-internal message) aborts, so that libFuzzer keeps the input as a crash.
#include "fuzz_entries.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <typeinfo>

namespace {
armsight::fuzz::Entry FindEntry() {
  for (const auto& t : armsight::fuzz::Targets()) {
    if (std::strcmp(t.name, ARMSIGHT_FUZZ_TARGET) == 0) return t.entry;
  }
  std::fprintf(stderr, "no fuzz entry '%s'\n", ARMSIGHT_FUZZ_TARGET);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const armsight::fuzz::Entry entry = FindEntry();
  try {
    entry(data, size);
  } catch (const std::exception& e) {
    const std::string reason = armsight::fuzz::UnclearReason(e);
    if (!reason.empty()) {
      std::fprintf(stderr, "unclear rejection: %s (%s): %s\n", reason.c_str(), typeid(e).name(), e.what());
      std::abort();
    }
  }
  return 0;
}
