#!/usr/bin/env bash
# Test of scripts/check-format.sh on copies of a project file in a scratch folder: it passes on
# the formatted copy, fails listing only the mis-formatted copy (glob mode), and with git checks
# tracked files only. Usage: check_format_selftest.sh SOURCE_DIR WORK_DIR
set -uo pipefail
src=$1
work=$2
check="$src/scripts/check-format.sh"
sample="$src/src/ompl_deform/fem/BoxMesher.h"
fails=0
expect() {  # expect STATUS REGEX DESCRIPTION -- ROOT
  local want=$1 regex=$2 what=$3 root=$5 out status
  out=$(bash "$check" "$root" 2>&1)
  status=$?
  if [ $status -ne "$want" ] || ! grep -Eq -- "$regex" <<<"$out"; then
    echo "FAIL: $what: exit $status (want $want), output:"
    echo "$out"
    fails=$((fails + 1))
  else
    echo "ok: $what"
  fi
}
rm -rf "$work" && mkdir -p "$work/tree/sub" || exit 1
cp "$src/.clang-format" "$work/tree/" && cp "$sample" "$work/tree/good.h" || exit 1
expect 0 "1 files \(glob\) formatted" "formatted copy passes" -- "$work/tree"
# Mis-formatted copy: every 2-space indent becomes 3 spaces.
sed 's/^  \([^ ]\)/   \1/' "$sample" >"$work/tree/sub/bad.cpp"
if cmp -s "$sample" "$work/tree/sub/bad.cpp"; then
  echo "FAIL: the mis-formatted copy equals the sample"
  exit 1
fi
expect 1 "^  sub/bad\.cpp$" "mis-formatted copy is listed" -- "$work/tree"
out=$(bash "$check" "$work/tree" 2>&1)
if grep -q "good\.h" <<<"$out"; then
  echo "FAIL: the formatted copy is listed"
  fails=$((fails + 1))
fi
# Build folders are not checked.
mkdir -p "$work/tree/build" && mv "$work/tree/sub/bad.cpp" "$work/tree/build/bad.cpp"
expect 0 "1 files \(glob\) formatted" "build folders are skipped" -- "$work/tree"
if command -v git >/dev/null 2>&1; then
  mv "$work/tree/build/bad.cpp" "$work/tree/sub/bad.cpp"
  git -C "$work/tree" init -q && git -C "$work/tree" add good.h sub/bad.cpp || exit 1
  sed 's/^  \([^ ]\)/   \1/' "$sample" >"$work/tree/untracked.h"
  expect 1 "^  sub/bad\.cpp$" "git: tracked mis-formatted file is listed" -- "$work/tree"
  out=$(bash "$check" "$work/tree" 2>&1)
  if grep -q "untracked\.h" <<<"$out"; then
    echo "FAIL: git: an untracked file is listed"
    fails=$((fails + 1))
  fi
  git -C "$work/tree" rm -q --cached sub/bad.cpp || exit 1
  expect 0 "1 files \(git ls-files\) formatted" "git: untracked files are not checked" -- "$work/tree"
fi
if [ $fails -ne 0 ]; then
  echo "$fails check(s) failed"
  exit 1
fi
echo "all checks passed"
