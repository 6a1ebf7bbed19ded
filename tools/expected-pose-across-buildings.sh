#!/bin/bash
# Registration near an expected pose (plumb register --expected-pose) across buildings, against
# the kidnapped search in the same run: one command.
#   tools/expected-pose-across-buildings.sh OUT [TRIALS=24] [SEED=42] [RADIUS=0.5] [HEADING=5]
# Benches every building of tools/lib/building-packs.sh on standard sweeps (as designed) and on
# mixed captures at mixed as-built sites, each trial registered kidnapped ("plumb"), near the
# truth moved within RADIUS metres and turned within HEADING degrees ("expected"), and near it
# moved 2 to 4 radii ("expected-off", which must be refused). Writes OUT/<building>-<kind>-
# expected.json and prints the table (tools/expected-pose-table.py).
set -euo pipefail
out=${1:?output folder}
trials=${2:-24}
seed=${3:-42}
radius=${4:-0.5}
heading=${5:-5}
root=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=lib/building-packs.sh
source "$root/tools/lib/building-packs.sh"
building_packs "$out" "$root"
for name in "${!models[@]}"; do
  for kind in standard mixed; do
    json="$out/$name-$kind-expected.json"
    [ -s "$json" ] && continue
    if [ $kind = standard ]; then opts=(--capture standard --as-built none)
    else opts=(--capture mixed --as-built mixed); fi
    echo "$name $kind" >&2
    "$plumb" bench registration --pack "$out/$name.plumbpack" --model "${models[$name]}" \
      --trials "$trials" --seed "$seed" --memory-trials 0 "${opts[@]}" --expected-pose-trials \
      --expected-radius "$radius" --expected-heading "$heading" --json -q > "$json.part"
    mv "$json.part" "$json"
  done
done
python3 "$root/tools/expected-pose-table.py" "$out"
