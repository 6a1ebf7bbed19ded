#!/bin/bash
# Registration across buildings, and the decision rule calibrated on some and tested on the
# others: one command.
#   tools/registration-across-buildings.sh OUT [TRIALS=24] [SEED=42]
# Prepares a pack of every building (the shared IFC models with rooms, the DAE house, the
# generated apartment and lab), benches each on standard sweeps (as designed) and on mixed
# captures on mixed as-built sites, and writes OUT/<building>-<kind>.csv with its .trials.csv.
# Then tools/decision-table.py trains on the apartment, duplex, AC90R1 and the DAE house and
# tests on the rest (both FZK-Haus files on one side); its output goes to OUT/decision.txt.
# Needs ../shared/data beside the clone and the release or ci build's plumb.
set -euo pipefail
out=${1:?output folder}
trials=${2:-24}
seed=${3:-42}
root=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=lib/building-packs.sh
source "$root/tools/lib/building-packs.sh"
building_packs "$out" "$root"
for name in "${!models[@]}"; do
  model=${models[$name]}
  pack="$out/$name.plumbpack"
  for kind in standard mixed; do
    csv="$out/$name-$kind.csv"
    [ -f "$csv.trials.csv" ] && continue
    if [ $kind = standard ]; then opts=(--capture standard --as-built none)
    else opts=(--capture mixed --as-built mixed); fi
    echo "$name $kind" >&2
    "$plumb" bench registration --pack "$pack" --model "$model" --trials "$trials" \
      --seed "$seed" --memory-trials 0 "${opts[@]}" --csv "$csv" -q > /dev/null
  done
done
both() { echo "$1=$out/$2-standard.csv.trials.csv,$out/$2-mixed.csv.trials.csv"; }
python3 "$root/tools/decision-table.py" --scores 0.8,0.85,0.9,0.93,0.95 --rule 0.9,0.1,0.01,0.1,0,0 \
  --firmness 0,0.05,0.1,0.15,0.2,0.3 \
  --train "$(both apt apt)" "$(both duplex duplex)" "$(both AC90R1 AC90R1)" "$(both house house)" \
  --test "$(both lab lab)" \
  "FZK=$out/AC20-standard.csv.trials.csv,$out/AC20-mixed.csv.trials.csv,$out/AC11-standard.csv.trials.csv,$out/AC11-mixed.csv.trials.csv" \
  "$(both IfcOpenHouse IfcOpenHouse)" "$(both sample sample)" "$(both example example)" \
  | tee "$out/decision.txt"
