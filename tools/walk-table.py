#!/usr/bin/env python3
"""The table of tools/walk-across-buildings.sh: per building, Plumb's registration along the
walk against the single registration at the start, from OUT/<building>-walk.json."""
import json
import os
import sys


def main():
    folder, buildings = sys.argv[1], sys.argv[2:]
    print("| building | walks | rooms entered (no pose) | live: median / p95 cm, median deg"
          " | review: median / p95 cm | single: median / p95 cm | registrations (wrong)"
          " | re-registration ms | kidnapped ms | RSS MB |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for b in buildings:
        path = os.path.join(folder, b + "-walk.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            m = json.load(f)["methods"]
        p, s = m["plumb"], m["single"]
        print("| %s | %d | %d (%d) | %.1f / %.1f, %.2f | %.1f / %.1f | %.1f / %.1f | %d (%d) | %.0f | %.0f | %.0f |" % (
            b, p["walks"], p["rooms_entered"], p["rooms_without_pose"],
            100 * p["median_room_t_err_m"], 100 * p["p95_room_t_err_m"], p["median_room_r_err_deg"],
            100 * p["median_review_t_err_m"], 100 * p["p95_review_t_err_m"],
            100 * s["median_room_t_err_m"], 100 * s["p95_room_t_err_m"],
            p["registrations"], p["wrong_reregistrations"], p["median_reregister_ms"],
            s["median_reregister_ms"], p["peak_rss_mb"]))


if __name__ == "__main__":
    main()
