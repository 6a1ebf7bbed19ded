#!/bin/bash
# Runs one libFuzzer target on its corpus for a while, then folds what it found into the kept
# corpus (tests/fuzz/corpus/<target>), smallest inputs first.
#   tools/fuzz/run.sh fuzz_recording_reader [seconds=600]
# Builds the `fuzz` preset's target first (clang). A finding stops the run and leaves the
# crashing input as ./crash-*; the exit status is then libFuzzer's (non-zero).
set -euo pipefail
target=${1:?which target: fuzz_pack_reader, fuzz_recording_reader or fuzz_portal_request}
seconds=${2:-600}
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "$target"
kept="tests/fuzz/corpus/$target"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$kept" "$work/found" "$work/merged"
if [ "$target" = fuzz_recording_reader ] && [ -z "$(ls -A "$kept")" ]; then
  python3 tools/fuzz/recording-seeds.py "$kept"
fi
if [ "$target" = fuzz_portal_request ] && [ -z "$(ls -A "$kept")" ]; then
  python3 tools/fuzz/portal-seeds.py "$kept"
fi
export LSAN_OPTIONS="suppressions=$root/tools/fuzz/lsan.supp"
"build/fuzz/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 "$work/found" "$kept"
"build/fuzz/bin/$target" -merge=1 "$work/merged" "$kept" "$work/found" >/dev/null 2>&1
rm -f "$kept"/*
cp "$work/merged"/* "$kept"/
echo "kept corpus: $(ls "$kept" | wc -l) inputs, $(du -sh "$kept" | cut -f1)"
