#!/usr/bin/env bash
# Example: an installed benchmark config run with `ompl-deform bench` (ompl::tools::Benchmark,
# one OMPL .log per view), ready for Planner Arena. Usage: run_benchmark.sh PREFIX OUTDIR
# (PREFIX: the install prefix of ompl_deform).
set -euo pipefail
prefix=$1 out=$2
mkdir -p "$out"
"$prefix/bin/ompl-deform" bench "$prefix/share/ompl_deform/benchmarks/configs/curtain_corridor_2d.cfg" \
  --runs 2 --time 0.5 --output "$out/corridor"
for view in aware ignore rigid; do
  grep -q "^Experiment curtain_corridor_2d" "$out/corridor.$view.log" ||
    { echo "run_benchmark: $out/corridor.$view.log is not an OMPL benchmark log" >&2; exit 1; }
done
echo "run_benchmark: logs in $out; make a Planner Arena database with OMPL's" \
  "scripts/ompl_benchmark_statistics.py $out/corridor.*.log -d corridor.db"
