#!/bin/bash
# Registration along walks across buildings: one command.
#   tools/walk-across-buildings.sh OUT [WALKS=20] [SEED=101] [BUILDINGS="apt lab ..."]
# Benches walks (`plumb bench walk`, mixed as-built sites, 5 frames a second) of 50 m through 8
# rooms in the buildings that have them (the generated apartment and lab, duplex, AC90R1),
# 30 m through 5 in both FZK-Haus files and 20 m through 3 in example.ifc, and prints the table
# (tools/walk-table.py) from OUT/<building>-walk.json. Copy the packs (and apt/, lab/) of an
# earlier run into OUT to skip preparing. Needs ../shared/data beside the clone.
set -euo pipefail
out=${1:?output folder}
walks=${2:-20}
seed=${3:-101}
buildings=${4:-apt lab duplex AC90R1 AC20 AC11 example}
root=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=lib/building-packs.sh
source "$root/tools/lib/building-packs.sh"
building_packs "$out" "$root"
declare -A shape=([apt]="50 8" [lab]="50 8" [duplex]="50 8" [AC90R1]="50 8" [AC20]="30 5"
                  [AC11]="30 5" [example]="20 3")
for name in $buildings; do
  result="$out/$name-walk.json"
  [ -f "$result" ] && continue
  read -r length rooms <<< "${shape[$name]}"
  echo "$name" >&2
  "$plumb" bench walk --pack "$out/$name.plumbpack" --model "${models[$name]}" \
    --walks "$walks" --seed "$seed" --walk-length "$length" --walk-rooms "$rooms" \
    --work "$out/work" --csv "$out/$name-walk.csv" --json -q > "$result.part"
  mv "$result.part" "$result"
done
python3 "$root/tools/walk-table.py" "$out" apt lab duplex AC90R1 AC20 AC11 example \
  | tee "$out/walk-table.md"
