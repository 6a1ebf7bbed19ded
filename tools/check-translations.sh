#!/usr/bin/env bash
# Fails when a translation file is stale (the sources have strings it lacks, or it keeps
# strings the sources dropped) or has unfinished entries.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for ts in "$root"/translations/plumb_*.ts; do
  name=$(basename "$ts")
  cp "$ts" "$work/$name"
  (cd "$root" && lupdate -silent -I app -I engine -no-obsolete -locations none app/studio \
    app/core/ParameterCatalog.cpp app/core/ErrorText.cpp -ts "$work/$name")
  if ! cmp -s "$ts" "$work/$name"; then
    echo "$name is stale: run tools/update-translations.sh and translate what it adds" >&2
    diff "$ts" "$work/$name" | head -20 >&2 || true
    status=1
  fi
  unfinished=$(grep -c 'type="unfinished"' "$ts" || true)
  if [ "$unfinished" != 0 ]; then
    echo "$name has $unfinished unfinished entries" >&2
    status=1
  fi
done
[ $status = 0 ] && echo "translations complete and current"
exit $status
