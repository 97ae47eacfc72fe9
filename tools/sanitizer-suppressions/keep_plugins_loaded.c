/* Preloaded into the OpenNI2 tests by tools/sanitize.sh (tests/CMakeLists.txt,
 * ARMSIGHT_OPENNI2_TEST_PRELOAD). openni::OpenNI::shutdown() dlclose()s its driver plugins
 * before LeakSanitizer's exit-time scan: what the drivers' globals still hold then looks leaked,
 * and the frames that allocated it point into unmapped code ("<unknown module>"). With dlclose a
 * no-op the plugins stay mapped, LeakSanitizer reaches their globals and can name any real leak's
 * frames. Only for sanitizer runs: nothing in armsight depends on unloading a library. */
#include <dlfcn.h>

int dlclose(void* handle) {
  (void)handle;
  return 0;
}
