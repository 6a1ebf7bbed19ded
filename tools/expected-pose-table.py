#!/usr/bin/env python3
"""The table of tools/expected-pose-across-buildings.sh: per building and capture, the kidnapped
search ("plumb") against the search near an expected pose ("expected") and near a wrong one
("expected-off"): success (registered within 5 cm and 1 degree), confidently wrong, refused,
median and p95 error of the registered, median milliseconds (scan features and search).

    tools/expected-pose-table.py OUT
"""
import glob
import json
import os
import statistics
import sys


def row(method):
    runs = method["runs"]
    n = len(runs)
    registered = [r for r in runs if r["status"] == "registered"]
    errors = sorted(100 * r["t_err_m"] for r in registered)
    p95 = errors[min(len(errors) - 1, int(0.95 * len(errors)))] if errors else 0.0
    return (n, 100 * method["success_rate"], 100 * method["false_confident_rate"],
            100 * (n - len(registered)) / max(n, 1),
            statistics.median(errors) if errors else 0.0, p95, method["median_ms"])


def main():
    out = sys.argv[1]
    header = "%-13s %-8s | %-33s | %-33s | %-20s" % (
        "building", "capture", "kidnapped: ok% wrong% cm ms", "expected: ok% wrong% cm p95 ms",
        "off: wrong% refused%")
    print(header)
    totals = {}
    for path in sorted(glob.glob(os.path.join(out, "*-expected.json"))):
        name, kind = os.path.basename(path)[: -len("-expected.json")].rsplit("-", 1)
        methods = json.load(open(path))["methods"]
        k, e, off = row(methods["plumb"]), row(methods["expected"]), row(methods["expected-off"])
        print("%-13s %-8s | %5.1f %5.1f %5.2f %6.0f          | %5.1f %5.1f %5.2f %5.2f %6.0f    "
              "| %5.1f %6.1f" % (name, kind, k[1], k[2], k[4], k[6], e[1], e[2], e[4], e[5],
                                 e[6], off[2], off[3]))
        for key, r in (("kidnapped", k), ("expected", e), ("off", off)):
            totals.setdefault((kind, key), []).append(r)
    for (kind, key), rows in sorted(totals.items()):
        print("mean %-8s %-10s ok %5.1f%% wrong %4.1f%% refused %5.1f%% median ms %5.0f" % (
            kind, key, statistics.mean(r[1] for r in rows), statistics.mean(r[2] for r in rows),
            statistics.mean(r[3] for r in rows), statistics.median(r[6] for r in rows)))


if __name__ == "__main__":
    main()
