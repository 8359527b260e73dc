#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite:
#  1. the full GoogleTest suite under CTest (Release build),
#  2. the util and FEM tests once more under AddressSanitizer + UndefinedBehaviorSanitizer,
#  3. a downstream project built against the installed package (find_package(ompl_deform)).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
./scripts/install-deps.sh
start=$(date +%s)

echo "== build and test (Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900

echo "== util and FEM tests under ASan + UBSan"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DEFORM_SANITIZE=ON \
  -DOMPL_DEFORM_FEM_ONLY=ON -DOMPL_DEFORM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$jobs" --target test_fem test_util
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1800

echo "== install and build a downstream project with find_package(ompl_deform)"
rm -rf build/install build/downstream
cmake --install build --prefix build/install >/dev/null
cmake -S tests/downstream -B build/downstream -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
cmake --build build/downstream -j"$jobs"
./build/downstream/downstream_fem
./build/downstream/downstream_plan "$PWD/demos/models/curtain_2d.gpm"

echo "== all tests passed in $(( $(date +%s) - start )) s"
