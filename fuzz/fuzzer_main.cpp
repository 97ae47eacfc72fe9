// One libFuzzer target: the entry function ARMSIGHT_FUZZ_ENTRY (fuzz/entries/fuzz_entries.hpp).
// A rejection with a clear std::exception is fine; an unclear one (a bare std::bad_alloc, a
// library-internal message) aborts, so that libFuzzer keeps the input as a crash.
#include "fuzz_entries.hpp"

#include <cstdio>
#include <cstdlib>
#include <typeinfo>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    armsight::fuzz::ARMSIGHT_FUZZ_ENTRY(data, size);
  } catch (const std::exception& e) {
    const std::string reason = armsight::fuzz::UnclearReason(e);
    if (!reason.empty()) {
      std::fprintf(stderr, "unclear rejection: %s (%s): %s\n", reason.c_str(), typeid(e).name(),
                   e.what());
      std::abort();
    }
  }
  return 0;
}
