#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite (.ci/run calls it):
#  1. asan:    Clang, -O1, AddressSanitizer + UndefinedBehaviorSanitizer + libFuzzer coverage:
#              the libraries, the CLI, every test and the fuzz targets; the WHOLE CTest suite
#              runs here, including a short run of each fuzz target (label "fuzz": from
#              its seed corpus, OMPL_DEFORM_FUZZ_RUNS inputs or OMPL_DEFORM_FUZZ_SECONDS).
#  2. tsan:    Clang, -O1, ThreadSanitizer: only the test executables whose code starts threads
#              (label "threads": planning's parallel edge costing, DataSetGenerator, the GP's
#              parallel training and prediction, the thread-safety tests), and only those run.
#  3. release: GCC Release build of the libraries, the CLI and the benchmarks (no tests: the
#              suite ran in 1; this build is what users install), installed and used by a
#              downstream project (find_package(ompl_deform)), which plans a demo problem.
#
# Time budget: CI has 2 cores and no compiler cache; everything must stay under 30 min on a
# clean clone. The old run (about 20 min) built everything in Release, ran the suite, then built
# the FEM library again under ASan. Now the suite runs once, under ASan + UBSan at -O1, which
# replaces the Release test run; the Release build keeps only what users install (no tests);
# TSan builds the libraries and only the seven threaded test executables; the fuzz targets
# share the ASan libraries and each runs at most OMPL_DEFORM_FUZZ_SECONDS (20 s; 10 targets, 2
# at a time: <= 100 s). Compile CPU of one heavy file (planning/DeformationPRMstar.cpp): GCC
# -O3 15 s, Clang -O1 TSan 11 s, Clang -O1 ASan + UBSan + fuzzer coverage 26 s, so the ASan
# build costs about 1.7 Release builds. Each phase prints its wall time and CPU time (user +
# sys); on 2 free cores a phase takes about CPU / 2. Not yet measured end to end on a free
# machine. Knobs if a phase grows: OMPL_DEFORM_FUZZ_SECONDS / OMPL_DEFORM_FUZZ_RUNS, the
# threaded list in tests/CMakeLists.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
./scripts/install-deps.sh
start=$(date +%s)
failed=()

# phase <name> <command...>: run one phase, print its wall and CPU time; a failing phase is
# reported at the end and the later phases still run (all failures in one CI run).
phase() {
  local name=$1
  shift
  echo "== $name"
  local t0 c0 c1
  t0=$(date +%s.%N)
  c0=$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)
  set +e
  (
    set -e
    "$@"
  )
  local rc=$?
  set -e
  [ $rc -eq 0 ] || failed+=("$name")
  c1=$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)
  awk -v n="$name" -v t0="$t0" -v t1="$(date +%s.%N)" -v c="$((c1 - c0))" \
    -v hz="$(getconf CLK_TCK)" \
    'BEGIN { printf "== time %s: %.0f s wall, %.1f s CPU (user + sys)\n", n, t1 - t0, c / hz }'
}

clang=(-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
  -DOMPL_DEFORM_BUILD_BENCHMARKS=OFF)
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1

asan_build() {
  cmake -S . -B build-asan -G Ninja "${clang[@]}" -DOMPL_DEFORM_BUILD_FUZZERS=ON >/dev/null
  cmake --build build-asan -j"$jobs"
}
tsan_build() {
  cmake -S . -B build-tsan -G Ninja "${clang[@]}" -DOMPL_DEFORM_TSAN=ON >/dev/null
  cmake --build build-tsan -j"$jobs" --target threaded_tests
}
release() {
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DOMPL_DEFORM_BUILD_TESTS=OFF >/dev/null
  cmake --build build -j"$jobs"
  rm -rf build/install build/downstream
  cmake --install build --prefix build/install >/dev/null
  cmake -S tests/downstream -B build/downstream -G Ninja \
    -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
  cmake --build build/downstream -j"$jobs"
  ./build/downstream/downstream_fem
  ./build/downstream/downstream_plan "$PWD/demos/models/curtain_2d.gpm"
}

phase "asan build (Clang -O1, ASan + UBSan, fuzz targets)" asan_build
phase "asan ctest (whole suite, fuzz targets included)" \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1200
phase "tsan build (threaded test executables)" tsan_build
phase "tsan ctest (label threads)" \
  ctest --test-dir build-tsan --output-on-failure -j"$jobs" --timeout 1200 -L threads
phase "release build, install, downstream project" release

if [ ${#failed[@]} -gt 0 ]; then
  printf '== FAILED: %s\n' "${failed[@]}"
  exit 1
fi
echo "== all tests passed in $(($(date +%s) - start)) s"
