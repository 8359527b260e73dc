#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite:
#  1. the full GoogleTest suite under CTest (Release build of the shared libraries; CLI, ROS
#     and format tests included),
#  2. the util and FEM tests once more under AddressSanitizer + UndefinedBehaviorSanitizer,
#  3. downstream projects built against the installed package: every module, and the FEM
#     component alone.
# scripts/test-sanitizers.sh runs the whole suite under ASan + UBSan and the threaded tests
# under ThreadSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
./scripts/install-deps.sh
start=$(date +%s)
phase() { echo "== $1 ($(($(date +%s) - start)) s)"; }

phase "build and test (Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900

phase "util and FEM tests under ASan + UBSan"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DEFORM_SANITIZE=ON \
  -DOMPL_DEFORM_FEM_ONLY=ON -DOMPL_DEFORM_BUILD_BENCHMARKS=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build build-asan -j"$jobs" --target test_fem test_util
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1800

phase "install and build downstream projects with find_package(ompl_deform)"
rm -rf build/install build/downstream build/downstream-fem
cmake --install build --prefix build/install >/dev/null
for d in downstream:tests/downstream downstream-fem:tests/downstream/fem_only; do
  cmake -S "${d#*:}" -B "build/${d%%:*}" -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
  cmake --build "build/${d%%:*}" -j"$jobs"
done
./build/downstream/downstream_fem
./build/downstream-fem/downstream_fem_only
./build/downstream/downstream_plan "$PWD/build/install/share/ompl_deform/demos/models/curtain_2d.gpm"
./build/install/bin/ompl-deform --version

phase "all tests passed"
