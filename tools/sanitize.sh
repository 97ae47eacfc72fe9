#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (with LeakSanitizer):
#   bash tools/sanitize.sh            # configure build-asan, build everything, run all of ctest
# CXX=clang++-14 picks another compiler (default: the system g++); ARMSIGHT_SANITIZE_JOBS sets
# the parallelism (default: nproc). Any sanitizer report aborts the test that triggered it, so
# "100% tests passed" means clean. Leaks inside third-party libraries that armsight cannot
# free are suppressed by tools/sanitizer-suppressions/lsan.supp (third-party frames only).
# Not part of .ci/run: it takes about an hour on 2 cores (docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=${ARMSIGHT_SANITIZE_JOBS:-$(nproc)}
dir=${ARMSIGHT_SANITIZE_DIR:-build-asan}
# EIGEN_MALLOC_ALREADY_ALIGNED=1: Eigen stops trusting glibc's 16-byte malloc alignment under
# ASan (__SANITIZE_ADDRESS__) and switches to its own offset allocator, while Debian's PCL,
# built without ASan, frees the same Eigen objects with plain free(): a "bad-free" in
# pcl::RandomSampleConsensus. With it, both sides allocate alike (glibc on x86-64 aligns to 16,
# Eigen's default alignment without AVX).
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizer-suppressions/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

start=$(date +%s)
# The OpenNI2 tests run with dlclose() a no-op (tools/sanitizer-suppressions/keep_plugins_loaded.c).
# GCC's ASan runtime is a shared library that must come first in LD_PRELOAD; clang links it in.
mkdir -p "$dir"
cc=${CC:-cc}
[[ ${CXX:-} == clang* ]] && cc=${CXX/clang++/clang}
"$cc" -shared -fPIC -O1 -o "$dir/keep_plugins_loaded.so" tools/sanitizer-suppressions/keep_plugins_loaded.c
preload="$(cd "$dir" && pwd)/keep_plugins_loaded.so"
if [[ ${CXX:-g++} != clang* ]]; then
  preload="$(${CXX:-g++} -print-file-name=libasan.so):$preload"
fi
# -O1 -g without NDEBUG: asserts stay on, stacks stay readable.
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  ${CXX:+-DCMAKE_CXX_COMPILER="$CXX"} \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DARMSIGHT_TEST_TIMEOUT_SCALE=5 \
  -DARMSIGHT_OPENNI2_TEST_PRELOAD="$preload" \
  "${launcher[@]}" >/dev/null
cmake --build "$dir" -j"$jobs"
built=$(date +%s)
echo "sanitize: build took $(( (built - start) / 60 )) min $(( (built - start) % 60 )) s"

status=0
ctest --test-dir "$dir" -j"$jobs" --output-on-failure --timeout 3000 || status=$?
done_=$(date +%s)
echo "sanitize: tests took $(( (done_ - built) / 60 )) min $(( (done_ - built) % 60 )) s (exit $status)"
exit $status
