#!/usr/bin/env bash
# Checks that the project's C++ files are formatted as .clang-format says: clang-format
# --dry-run -Werror over the tracked *.cpp / *.h files (git ls-files when ROOT is the top of a
# git work tree, else every *.cpp / *.h under ROOT outside build*/ and .git/), then lists the
# files that differ. Exit 0: all formatted; 1: some differ; 2: the check could not run.
# Usage: scripts/check-format.sh [ROOT]   (CLANG_FORMAT=... picks the binary)
set -uo pipefail
root=$(cd "${1:-$(dirname "$0")/..}" && pwd) || exit 2
cf=${CLANG_FORMAT:-}
if [ -z "$cf" ]; then
  for c in clang-format-14 clang-format; do
    if command -v "$c" >/dev/null 2>&1; then cf=$c; break; fi
  done
fi
if [ -z "$cf" ] || ! command -v "$cf" >/dev/null 2>&1; then
  echo "check-format: clang-format not found (scripts/install-deps.sh installs it)" >&2
  exit 2
fi
if [ ! -f "$root/.clang-format" ]; then
  echo "check-format: $root/.clang-format is missing" >&2
  exit 2
fi
cd "$root" || exit 2
files=()
top=$(git rev-parse --show-toplevel 2>/dev/null || true)
if command -v git >/dev/null 2>&1 && [ -n "$top" ] && [ "$(cd "$top" && pwd)" = "$root" ]; then
  how="git ls-files"
  while IFS= read -r -d '' f; do
    [ -f "$f" ] && files+=("$f")  # tracked but deleted in the work tree: nothing to check
  done < <(git ls-files -z -- '*.cpp' '*.h')
else
  how="glob"
  while IFS= read -r -d '' f; do files+=("${f#./}"); done < <(
    find . \( -name 'build*' -o -name .git \) -prune -o -type f \( -name '*.cpp' -o -name '*.h' \) \
      -print0 | sort -z)
fi
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format: no C++ files found under $root ($how)" >&2
  exit 2
fi
log=$(mktemp) || exit 2
trap 'rm -f "$log"' EXIT
printf '%s\0' "${files[@]}" | xargs -0 "$cf" --style=file --dry-run -Werror 2>"$log" >/dev/null
status=$?
mapfile -t bad < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' \
  "$log" | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files ($how) differ from .clang-format:"
  printf '  %s\n' "${bad[@]}"
  echo "fix with: (cd $root && $cf -i ${bad[*]})"
  exit 1
fi
if [ $status -ne 0 ]; then
  echo "check-format: $cf failed:" >&2
  cat "$log" >&2
  exit 2
fi
echo "check-format: ${#files[@]} files ($how) formatted as .clang-format says"
