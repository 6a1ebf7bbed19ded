#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted as .clang-format says, naming each (run
# clang-format -i on them). Outside a git checkout, every source under app, engine and tests.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
else
  mapfile -t files < <(find app engine tests -name '*.cpp' -o -name '*.h')
fi
report=$(mktemp)
trap 'rm -f "$report"' EXIT
if ! clang-format --dry-run --Werror "${files[@]}" 2>"$report"; then
  grep 'error:' "$report" | cut -d: -f1 | sort -u | sed 's/^/not formatted: /' >&2
  exit 1
fi
echo "formatting: ${#files[@]} files as .clang-format says"
