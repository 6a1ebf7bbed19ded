#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy: every warning an error) on the C++ files a change touches, so CI
# holds the rule without the hour a whole-tree run takes on two cores.
#
# The change: the work tree against the base, which is $PLUMB_TIDY_BASE when set, else the commit
# named in .ci/tidy-base (where the last landing ended; each stop moves it forward). A touched
# header brings its own .cpp; diagnostics are reported only in the files touched, not in the
# untouched headers they include.
#
# Usage: tools/check-tidy.sh BUILD_DIR   (a build with compile_commands.json)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:?usage: check-tidy.sh BUILD_DIR}
cd "$root"
if ! command -v clang-tidy >/dev/null; then
  echo "clang-tidy is not installed (tools/setup.sh installs it)" >&2
  exit 1
fi
if [[ ! -f "$build/compile_commands.json" ]]; then
  echo "$build/compile_commands.json: no compile database (configure with cmake --preset ci)" >&2
  exit 1
fi
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: no change to check"
  exit 0
fi
base=${PLUMB_TIDY_BASE:-$(tr -d '[:space:]' < .ci/tidy-base)}
if ! git rev-parse --quiet --verify "$base^{commit}" >/dev/null; then
  echo ".ci/tidy-base: commit '$base' is not in this clone (a shallow clone?); checking the last commit only" >&2
  base=HEAD~1
fi

mapfile -t touched < <(git diff --name-only --diff-filter=AMR "$base" -- \
  'app/*.cpp' 'app/*.h' 'engine/*.cpp' 'engine/*.h' 'tests/*.cpp' 'tests/*.h')
declare -A sources=()
for f in "${touched[@]}"; do
  case "$f" in
    *.cpp) sources[$f]=1 ;;
    *.h) [[ -f "${f%.h}.cpp" ]] && sources[${f%.h}.cpp]=1 ;;
  esac
done
# Only files the build compiles have their flags in the database.
mapfile -t compiled < <(for f in "${!sources[@]}"; do
  grep -qF "\"file\": \"$root/$f\"" "$build/compile_commands.json" && echo "$f"
done | sort)
if [[ ${#compiled[@]} -eq 0 ]]; then
  echo "clang-tidy: no compiled C++ file changed since ${base:0:12}"
  exit 0
fi
# The C API's header (engine/headset/include) is C99, not C++: the C++ rules do not hold for it
# (its names are C's, its typedefs C's); headset_c_api_test compiles it as C with every warning.
headers=$(printf '%s\n' "${touched[@]}" | grep '\.h$' | grep -v '^engine/headset/include/' |
  sed 's/[.]/[.]/g' | paste -sd'|' || true)
filter="^$root/(${headers:-NONE})\$"
report=$(mktemp)
trap 'rm -f "$report"' EXIT
jobs=$(nproc)
printf '%s\n' "${compiled[@]}" |
  xargs -P "$jobs" -I{} sh -c 'clang-tidy -p "$1" --quiet --header-filter="$2" "$3" >"$4.$$" 2>&1 || { cat "$4.$$" >>"$4"; echo "FAILED $3" >>"$4"; }; rm -f "$4.$$"' \
    _ "$build" "$filter" {} "$report"
if [[ -s "$report" ]]; then
  grep -E 'error:|FAILED' "$report" >&2 || cat "$report" >&2
  echo "clang-tidy: problems in files changed since ${base:0:12} (see above)" >&2
  exit 1
fi
echo "clang-tidy: ${#compiled[@]} files changed since ${base:0:12}, no warning"
