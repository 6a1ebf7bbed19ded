#!/bin/bash
# Registration from the headset's own mesh of the room against registration from its depth
# frames, on the same trials, in every building: one command.
#   tools/mesh-vs-depth.sh OUT [TRIALS=24] [SEED=42]
# Prepares the packs as tools/registration-across-buildings.sh does (into OUT, kept), benches
# each building on standard sweeps (as designed) and on mixed captures on mixed as-built sites
# with --mesh-captures, and prints one row per building, capture and method (plumb = depth,
# mesh = the device mesh of the same sweep). Needs ../shared/data beside the clone.
set -euo pipefail
out=${1:?output folder}
trials=${2:-24}
seed=${3:-42}
root=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=lib/building-packs.sh
source "$root/tools/lib/building-packs.sh"
building_packs "$out" "$root"
for name in $(printf '%s\n' "${!models[@]}" | sort); do
  for kind in standard mixed; do
    json="$out/$name-$kind-mesh.json"
    [ -s "$json" ] && continue
    if [ $kind = standard ]; then opts=(--capture standard --as-built none)
    else opts=(--capture mixed --as-built mixed); fi
    echo "$name $kind" >&2
    "$plumb" bench registration --pack "$out/$name.plumbpack" --model "${models[$name]}" \
      --trials "$trials" --seed "$seed" --memory-trials 0 --mesh-captures "${opts[@]}" --json -q \
      > "$json"
  done
done
python3 - "$out" <<'PY'
import glob, json, os, statistics, sys
print("| building | capture | from | trials | right | wrong | median error of the right, cm "
      "| median ms |")
print("|---|---|---|---|---|---|---|---|")
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*-mesh.json"))):
    name, kind = os.path.basename(path)[:-len("-mesh.json")].rsplit("-", 1)
    for method, label in (("plumb", "depth"), ("mesh", "mesh")):
        m = json.load(open(path))["methods"][method]
        # Right: registered within 5 cm and 1 degree at the headset (the bench's success).
        right = [r["t_err_m"] for r in m["runs"]
                 if r["status"] == "registered" and r["t_err_m"] < 0.05 and r["r_err_deg"] < 1]
        error = f"{100 * statistics.median(right):.2f}" if right else "-"
        print(f"| {name} | {kind} | {label} | {m['trials']} | {100 * m['success_rate']:.0f} % "
              f"| {100 * m['false_confident_rate']:.0f} % | {error} | {m['median_ms']:.0f} |")
PY
