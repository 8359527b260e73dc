#!/usr/bin/env bash
# Inputs and outputs of every command (issue 14): non-regular outputs (FIFOs, /dev/null,
# directories, symlinks to them) are refused and left alone, an output that is one of the
# command's inputs is refused and the input stays byte-identical, output folders are checked
# before any work, huge (sparse) inputs fail at once, and unknown subcommands are errors.
# Usage: io_hardening.sh EXE SRC WORK CASE
set -u
EXE=$1
SRC=$2
WORK=$3
CASE=$4
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK" || exit 1
DS=$SRC/demos/models/curtain_2d.ds
fails=0

fail() {
  echo "FAIL: $*"
  fails=$((fails + 1))
}

# expect_error <regex> <command...>: the command exits non-zero and its output matches regex.
expect_error() {
  local regex=$1
  shift
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ $rc -eq 0 ]; then
    fail "exit 0 from: $* (output: $out)"
  elif ! grep -Eq -- "$regex" <<<"$out"; then
    fail "output of '$*' does not match '$regex': $out"
  fi
  LAST_OUTPUT=$out
}

# unchanged <file> <copy>: the file still has the bytes of its copy.
unchanged() {
  cmp -s "$1" "$2" || fail "$1 was modified"
}

case $CASE in
non_regular_outputs)
  mkfifo fifo
  ln -s fifo link_to_fifo
  mkdir adir
  for out in fifo link_to_fifo; do
    expect_error "is a FIFO, not a regular file; refusing to replace it" \
      "$EXE" train --data "$DS" --out "$out" --quiet
    [ -p fifo ] || fail "fifo is no longer a FIFO after --out $out"
  done
  expect_error "adir: output exists and is a directory" "$EXE" train --data "$DS" --out adir
  [ -d adir ] || fail "adir replaced"
  expect_error "/dev/null: output exists and is a character device" \
    "$EXE" train --data "$DS" --out /dev/null
  [ -c /dev/null ] || fail "/dev/null is no longer a character device"
  # The check comes before the work: nothing was loaded or trained.
  grep -q "rows (loaded" <<<"$LAST_OUTPUT" && fail "train loaded the data before refusing"
  expect_error "--svg: fifo: output exists and is a FIFO" \
    "$EXE" plan "$SRC/demos/scenes/curtain_corridor_2d.yaml" --svg fifo --no-simulate
  expect_error "--csv: /dev/null: output exists and is a character device" \
    "$EXE" plan "$SRC/demos/scenes/curtain_corridor_2d.yaml" --csv /dev/null --no-simulate
  expect_error "--out: fifo: output exists and is a FIFO" \
    "$EXE" generate --object foam_cube --dim 3 --count 1 --seed 1 --out fifo -q
  expect_error "--out: fifo: output exists and is a FIFO" \
    "$EXE" simulate "$SRC/demos/fem/cantilever_static.yaml" --out fifo
  expect_error "--svg: fifo: output exists and is a FIFO" \
    "$EXE" evaluate --data "$DS" --svg fifo --no-cv
  [ -p fifo ] || fail "fifo is no longer a FIFO"
  [ -c /dev/null ] || fail "/dev/null is no longer a character device"
  ;;
output_is_input)
  cp "$DS" data.ds && cp data.ds data.orig
  expect_error "--out: data.ds is the input --data \(data.ds\); refusing to overwrite an input" \
    "$EXE" train --data data.ds --out data.ds
  expect_error "is the input --data" "$EXE" train --data data.ds --out ./data.ds
  ln data.ds hardlink.ds
  expect_error "is the input --data" "$EXE" train --data data.ds --out hardlink.ds
  ln -s data.ds symlink.ds
  expect_error "is the input --data" "$EXE" train --data symlink.ds --out data.ds
  expect_error "--svg: data.ds is the input --data" \
    "$EXE" evaluate --data data.ds --svg data.ds --no-cv
  expect_error "--predictions: data.ds is the input --data" \
    "$EXE" evaluate --data data.ds --predictions data.ds
  unchanged data.ds data.orig
  # plan: the scene, a model file it loads, a roadmap given as input.
  mkdir -p scenes models
  cp "$SRC/demos/scenes/curtain_corridor_2d.yaml" scenes/ && cp scenes/curtain_corridor_2d.yaml scene.orig
  cp "$SRC/demos/models/curtain_2d.gpm" models/ && cp models/curtain_2d.gpm model.orig
  expect_error "--svg: scenes/curtain_corridor_2d.yaml is the input scene" \
    "$EXE" plan scenes/curtain_corridor_2d.yaml --svg scenes/curtain_corridor_2d.yaml --no-simulate
  expect_error "--csv: models/curtain_2d.gpm is the input deformable 'curtain_left' model" \
    "$EXE" plan scenes/curtain_corridor_2d.yaml --csv models/curtain_2d.gpm --no-simulate
  expect_error "--roadmap-out: scene.orig is the input --roadmap-in" \
    "$EXE" plan scenes/curtain_corridor_2d.yaml --roadmap-in scene.orig --roadmap-out scene.orig
  expect_error "--csv: ./x.csv is also the output --svg" \
    "$EXE" plan scenes/curtain_corridor_2d.yaml --svg x.csv --csv ./x.csv --no-simulate
  unchanged scenes/curtain_corridor_2d.yaml scene.orig
  unchanged models/curtain_2d.gpm model.orig
  # generate: the mesh given as --object; merge: a shard file.
  cp "$SRC/demos/scenes/pyramid.obj" mesh.obj && cp mesh.obj mesh.orig
  expect_error "--out: mesh.obj is the input --object" \
    "$EXE" generate --object mesh.obj --dim 3 --count 1 --seed 1 --out mesh.obj -q
  unchanged mesh.obj mesh.orig
  expect_error "--merge: data.ds is the input shard file" \
    "$EXE" generate --merge data.ds data.ds
  unchanged data.ds data.orig
  # simulate: the scene file.
  cp "$SRC/demos/fem/cantilever_static.yaml" fem.yaml && cp fem.yaml fem.orig
  expect_error "--out: fem.yaml is the input scene" "$EXE" simulate fem.yaml --out fem.yaml
  unchanged fem.yaml fem.orig
  ;;
output_folder)
  expect_error "output folder 'nodir' does not exist" \
    "$EXE" bench "$SRC/tests/data/cli/bench_tiny.cfg" --output nodir/x
  grep -q "wrote" <<<"$LAST_OUTPUT" && fail "bench claims to have written a log: $LAST_OUTPUT"
  grep -q "planner(s) x" <<<"$LAST_OUTPUT" && fail "bench ran before checking its output folder"
  [ -e nodir ] && fail "nodir was created"
  ls ./*.log >/dev/null 2>&1 && fail "bench wrote a log elsewhere: $(ls ./*.log)"
  expect_error "--out: nodir/m.gpm: output folder 'nodir' does not exist" \
    "$EXE" train --data "$DS" --out nodir/m.gpm
  grep -q "rows (loaded" <<<"$LAST_OUTPUT" && fail "train loaded the data before the check"
  expect_error "--out: nodir/x.ds: output folder 'nodir' does not exist" \
    "$EXE" generate --object foam_cube --dim 3 --count 1 --seed 1 --out nodir/x.ds -q
  expect_error "--svg: nodir/p.svg: output folder 'nodir' does not exist" \
    "$EXE" plan "$SRC/demos/scenes/curtain_corridor_2d.yaml" --svg nodir/p.svg --no-simulate
  grep -q "plan: " <<<"$LAST_OUTPUT" && fail "plan planned before checking --svg"
  expect_error "--out: nodir/s.vtu: output folder 'nodir' does not exist" \
    "$EXE" simulate "$SRC/demos/fem/cantilever_static.yaml" --out nodir/s.vtu
  grep -q "static solve" <<<"$LAST_OUTPUT" && fail "simulate solved before checking --out"
  ;;
huge_inputs)
  # Sparse files: no disk is used, and each must fail from its size or its first line.
  head -3 "$DS" | sed 's/^rows .*/rows 100000000/' >sparse.ds
  truncate -s 2G sparse.ds
  expect_error "sparse.ds:4: line longer than 16777216 bytes" \
    "$EXE" train --data sparse.ds --out m.gpm
  truncate -s 5G huge.ds
  expect_error "huge.ds: data set is 5368709120 bytes, larger than the limit of 4294967296" \
    "$EXE" train --data huge.ds --out m.gpm
  head -3 "$DS" | sed 's/^rows .*/rows 100000000/' >lying.ds
  echo end >>lying.ds
  expect_error "lying.ds:3: header says 100000000 rows, but the 4 bytes after it hold at most 0" \
    "$EXE" train --data lying.ds --out m.gpm
  for ext in obj stl node msh; do
    truncate -s 2G "mesh.$ext"
    expect_error "mesh.$ext: .* is 2147483648 bytes, larger than the limit of 1073741824" \
      "$EXE" generate --object "mesh.$ext" --dim 3 --count 1 --seed 1 --out x.ds -q
  done
  truncate -s 600M big.node
  expect_error "big.node:1: line longer than 16777216 bytes" \
    "$EXE" generate --object big.node --dim 3 --count 1 --seed 1 --out x.ds -q
  truncate -s 600M big.obj
  expect_error "big.obj:1: line longer than 16777216 bytes" \
    "$EXE" generate --object big.obj --dim 3 --count 1 --seed 1 --out x.ds -q
  truncate -s 1G scene.yaml
  expect_error "scene.yaml: scene file is 1073741824 bytes, larger than the limit of 16777216" \
    "$EXE" plan scene.yaml
  expect_error "scene.yaml: scene file is 1073741824 bytes, larger than the limit of 16777216" \
    "$EXE" simulate scene.yaml --out s.vtu
  cp "$SRC/tests/data/cli/bench_tiny.cfg" bench.cfg
  truncate -s 1G bench.cfg
  expect_error "bench.cfg: benchmark config is 1073741824 bytes, larger than the limit" \
    "$EXE" bench bench.cfg
  mkdir -p scenes models
  sed 's|../models/curtain_2d.gpm|../models/big.gpm|' \
    "$SRC/demos/scenes/curtain_corridor_2d.yaml" >scenes/s.yaml
  head -c 30 "$SRC/demos/models/curtain_2d.gpm" >models/big.gpm
  truncate -s 3G models/big.gpm
  expect_error "big.gpm: line 2 is longer than 16777216 bytes" "$EXE" plan scenes/s.yaml
  head -1 "$SRC/demos/models/curtain_2d.gpm" >models/big.gpm
  sed -n 2p "$SRC/demos/models/curtain_2d.gpm" | sed 's/"rows":4029/"rows":100000000/' \
    >>models/big.gpm
  expect_error "big.gpm: header field 'rows' = 100000000 needs more than the 0 payload bytes" \
    "$EXE" plan scenes/s.yaml
  printf 'ompl_deform_roadmap 3\n' >big.roadmap
  truncate -s 2G big.roadmap
  expect_error "big.roadmap: roadmap file is 2147483648 bytes, larger than the limit of 1073741824" \
    "$EXE" plan "$SRC/demos/scenes/curtain_corridor_2d.yaml" --roadmap-in big.roadmap
  ;;
bench_run_count)
  sed 's/^run_count = .*/run_count = 1e20/' "$SRC/tests/data/cli/bench_tiny.cfg" >runs.cfg
  sed -i "s|^scene = .*|scene = $SRC/demos/scenes/curtain_corridor_2d.yaml|" runs.cfg
  expect_error "runs.cfg: \[benchmark\] run_count: 1e20 runs is more than the limit of 1000000" \
    "$EXE" bench runs.cfg
  ;;
unknown_subcommand)
  expect_error "unknown subcommand 'frobnicate' \(expected one of: simulate, generate, train, evaluate, plan, bench" \
    "$EXE" frobnicate --help
  expect_error "unknown subcommand 'frobnicate'" "$EXE" frobnicate
  "$EXE" --help >/dev/null 2>&1 || fail "ompl-deform --help failed"
  "$EXE" train --help >/dev/null 2>&1 || fail "ompl-deform train --help failed"
  ;;
*)
  fail "unknown case $CASE"
  ;;
esac
if [ $fails -gt 0 ]; then
  echo "$fails check(s) failed"
  exit 1
fi
echo "all checks passed ($CASE)"
