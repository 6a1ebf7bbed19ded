#!/bin/bash
# The review of walks across buildings: one command.
#   tools/walk-review-across-buildings.sh OUT [WALKS=8] [SEED=101] [BUILDINGS="apt lab duplex AC90R1"]
# Benches walks of 50 m through 8 rooms (`plumb bench walk --review`, mixed as-built sites, 5
# frames a second) in the buildings that have them, reviews each with every frame in its own
# pose (refined, and as the walk registered it) and against a review from the true poses, and
# prints the table (tools/walk-review-table.py) from OUT/<building>-walk-review.json. Copy the
# packs (and apt/, lab/) of an earlier run into OUT to skip preparing. Needs ../shared/data
# beside the clone.
set -euo pipefail
out=${1:?output folder}
walks=${2:-8}
seed=${3:-101}
buildings=${4:-apt lab duplex AC90R1}
root=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=lib/building-packs.sh
source "$root/tools/lib/building-packs.sh"
building_packs "$out" "$root"
for name in $buildings; do
  result="$out/$name-walk-review.json"
  [ -f "$result" ] && continue
  echo "$name" >&2
  "$plumb" bench walk --pack "$out/$name.plumbpack" --model "${models[$name]}" \
    --walks "$walks" --seed "$seed" --review --memory-walks 0 \
    --work "$out/work" --csv "$out/$name-walk-review.csv" --json -q > "$result.part"
  mv "$result.part" "$result"
done
# shellcheck disable=SC2086
python3 "$root/tools/walk-review-table.py" "$out" $buildings | tee "$out/walk-review-table.md"
