#!/usr/bin/env python3
"""The table of tools/walk-review-across-buildings.sh: per building, how many of the elements a
review from the true poses has in view get the same verdict from the walk's own review (each
frame in its refined pose, and in the walk registration's), with the poses' error, from
OUT/<building>-walk-review.json."""
import json
import os
import sys


def main():
    folder, buildings = sys.argv[1], sys.argv[2:]
    print("| building | walks | elements in view (truth) | same verdict: refined / unrefined"
          " | refined pose: median / p95 cm | unrefined: median / p95 cm |")
    print("|---|---|---|---|---|---|")
    for b in buildings:
        path = os.path.join(folder, b + "-walk-review.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            p = json.load(f)["methods"]["plumb"]
        if "review_elements" not in p:
            continue
        print("| %s | %d | %d | %.1f / %.1f %% | %.1f / %.1f | %.1f / %.1f |" % (
            b, p["walks"], p["review_elements"], 100 * p["review_same_share"],
            100 * p["unrefined_review_same_share"], 100 * p["median_refined_t_err_m"],
            100 * p["p95_refined_t_err_m"], 100 * p["median_review_t_err_m"],
            100 * p["p95_review_t_err_m"]))


if __name__ == "__main__":
    main()
