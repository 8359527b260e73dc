#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite:
#  1. every test (GoogleTest suites, CLI, ROS and format tests, a short run of every fuzz
#     target) in one optimised Clang build of the shared libraries under AddressSanitizer +
#     UndefinedBehaviorSanitizer (leak checking on);
#  2. the test cases whose code starts threads once more, under ThreadSanitizer (Clang; target
#     threaded_tests), reading the curtain test model the first phase made;
#  3. downstream projects built against the installed package: all modules, the FEM component
#     alone, and the README's C++ examples (examples/), which are also run.
# scripts/demo.sh builds the plain GCC Release build that users run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
./scripts/install-deps.sh
start=$(date +%s)
phase() { echo "== $1 ($(($(date +%s) - start)) s)"; }
common=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
  -DOMPL_DEFORM_PCH=ON)
ctest_args=(--output-on-failure -j"$jobs" --timeout 1800)

phase "build and test everything under ASan + UBSan (Clang, with the fuzz targets)"
cmake -S . -B build-asan "${common[@]}" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS=-gline-tables-only -DOMPL_DEFORM_BUILD_FUZZERS=ON \
  -DOMPL_DEFORM_FUZZ_COVERAGE=OFF >/dev/null
cmake --build build-asan -j"$jobs"
# The curtain model of the planning tests, made once here and read again by the TSan phase.
export OMPL_DEFORM_TEST_SHARED_CACHE=$PWD/build-asan/tests/shared-cache
rm -rf "$OMPL_DEFORM_TEST_SHARED_CACHE"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp ctest --test-dir build-asan "${ctest_args[@]}"

phase "threaded test cases under ThreadSanitizer (Clang)"
cmake -S . -B build-tsan "${common[@]}" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS=-gline-tables-only -DOMPL_DEFORM_TSAN=ON \
  -DOMPL_DEFORM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-tsan -j"$jobs" --target threaded_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
  ctest --test-dir build-tsan "${ctest_args[@]}" \
  -R "$(sed -n 's/^OMPL_DEFORM_THREAD_TEST_REGEX:STRING=//p' build-tsan/CMakeCache.txt)"

phase "install and build downstream projects with find_package(ompl_deform)"
inst=build-asan/install
rm -rf "$inst" build-asan/downstream build-asan/downstream-fem build-asan/examples
cmake --install build-asan --prefix "$inst" >/dev/null
for d in downstream:tests/downstream downstream-fem:tests/downstream/fem_only examples:examples; do
  cmake -S "${d#*:}" -B "build-asan/${d%%:*}" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_PREFIX_PATH="$PWD/$inst" >/dev/null
  cmake --build "build-asan/${d%%:*}" -j"$jobs"
done
./build-asan/downstream/downstream_fem
./build-asan/downstream-fem/downstream_fem_only
./build-asan/examples/swap_into_ompl "$PWD/$inst/share/ompl_deform/demos/models/curtain_2d.gpm"
./build-asan/examples/compare_planners "$PWD/$inst/share/ompl_deform/demos/scenes/curtain_corridor_2d.yaml" 1
"./$inst/bin/ompl-deform" --version

phase "all tests passed"
