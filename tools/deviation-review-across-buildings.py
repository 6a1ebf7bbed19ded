#!/usr/bin/env python3
"""Deviation review's flags against the truth, across buildings, with the pose from registration.

    tools/deviation-review-across-buildings.py PACKS OUT [TRIALS=8]

PACKS is an output folder of tools/registration-across-buildings.sh (its packs, and the rooms of
its trials in <building>-mixed.csv.trials.csv). For each shared IFC building and trial, `plumb
simulate --random-as-built` draws a site that differs from the model in the trial's room (one wall
built 1.5 to 10 cm off, half the time a small element missing, one or two pieces of clutter),
`plumb review` registers the sweep and reviews it, and again at the truth pose (truth.json) to
tell the registration's share of the errors from the review's.

A flag is "out of tolerance" or "missing"; "uncertain" is not a flag. An element should be
flagged when it was moved by more than its tolerance, or removed. Over the elements the review
observed: precision = right flags / flags, recall = right flags / elements that should be flagged.
Writes OUT/<building>.trials.csv and prints one row per building and pose.
"""
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "..", "shared", "data")
MODELS = {
    "AC20": "ifc/AC20-FZK-Haus.ifc", "AC11": "ifc/AC11-FZK-Haus-IFC.ifc",
    "AC90R1": "ifc/AC90R1-niedriha-V2-2x3.ifc", "IfcOpenHouse": "ifc/IfcOpenHouse_IFC4.ifc",
    "duplex": "ifc/duplex.ifc", "example": "ifc/example.ifc",
    "sample": "ifc/tested_sample_project.ifc",
}
FLAGS = {"out of tolerance", "missing"}


def plumb():
    for build in ("release", "ci"):
        path = os.path.join(ROOT, "build", build, "bin", "plumb")
        if os.access(path, os.X_OK):
            return path
    sys.exit("no plumb built (cmake --build --preset release)")


def rooms(packs, building, trials):
    path = os.path.join(packs, building + "-mixed.csv.trials.csv")
    rows = [r for r in csv.DictReader(open(path)) if r["method"] == "plumb"]
    return [int(r["room"]) for r in rows[:trials]]


def review(tool, model, pack, session, extra):
    out = session + extra[0] + ".json" if extra else session + ".json"
    table = out[:-5] + ".csv"
    run = subprocess.run([tool, "review", "--model", model, "--pack", pack, "--session", session,
                          "--json", "-q", "--csv", table] + extra[1:],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        return None, run.stderr.strip().splitlines()[-1:]
    result = json.loads(run.stdout)
    return result, list(csv.DictReader(open(table)))


def judge(rows, truth):
    """Counts of one review: right flags, wrong flags, missed (observed), unseen."""
    moved = {m["globalId"]: sum(x * x for x in m["offsetM"]) ** 0.5 for m in truth["moved"]}
    removed = set(truth["removed"])
    listed = {r["GlobalId"]: r for r in rows}
    counts = {"tp": 0, "fp": 0, "fn": 0, "unseen": 0, "uncertainPositive": 0}
    positives = set(removed)
    for gid, offset in moved.items():
        row = listed.get(gid)
        # Not listed: the sweep did not see it. Every tolerance DIN 18202 gives a wall is under 2 cm.
        tolerance = float(row["tolerance_m"]) if row else 0.02
        if offset > tolerance:
            positives.add(gid)
    for gid in positives:
        row = listed.get(gid)
        if not row or row["status"] == "not observed":
            counts["unseen"] += 1
        elif row["status"] in FLAGS:
            counts["tp"] += 1
        else:
            counts["fn"] += 1
            counts["uncertainPositive"] += row["status"] == "uncertain"
    for gid, row in listed.items():
        if row["status"] in FLAGS and gid not in positives:
            counts["fp"] += 1
    return counts


def rates(total):
    flags = total["tp"] + total["fp"]
    should = total["tp"] + total["fn"]
    precision = total["tp"] / flags if flags else float("nan")
    recall = total["tp"] / should if should else float("nan")
    return precision, recall


def main():
    packs, out = sys.argv[1], sys.argv[2]
    trials = int(sys.argv[3]) if len(sys.argv) > 3 else 8
    tool = plumb()
    os.makedirs(out, exist_ok=True)
    print("building  pose        trials  reviewed  flags  right  wrong  missed  (uncertain)  unseen  "
          "precision  recall")
    for building, relative in MODELS.items():
        model = os.path.join(DATA, relative)
        pack = os.path.join(packs, building + ".plumbpack")
        rows_out = []
        totals = {"registered": dict.fromkeys(["tp", "fp", "fn", "unseen", "uncertainPositive"], 0),
                  "truth": dict.fromkeys(["tp", "fp", "fn", "unseen", "uncertainPositive"], 0)}
        reviewed = {"registered": 0, "truth": 0}
        for trial, room in enumerate(rooms(packs, building, trials)):
            session = os.path.join(out, f"{building}-{trial}")
            subprocess.run([tool, "simulate", "--model", model, "--pack", pack, "--room", str(room),
                            "--seed", str(1000 + trial), "--random-as-built", "-o", session, "-q"],
                           check=True, stdout=subprocess.DEVNULL)
            truth = json.load(open(os.path.join(session, "truth.json")))["deviations"]
            for pose, extra in (("registered", []),
                                ("truth", ["-truth", "--pose-file",
                                           os.path.join(session, "truth.json")])):
                result, rows = review(tool, model, pack, session, extra)
                status = result["registration"]["status"] if result else "failed"
                counts = judge(rows, truth) if result and status == "registered" or \
                    (result and pose == "truth") else None
                if counts:
                    reviewed[pose] += 1
                    for k, v in counts.items():
                        totals[pose][k] += v
                error = result["registration"].get("errorToTruth", {}) if result else {}
                rows_out.append({"building": building, "trial": trial, "room": room, "pose": pose,
                                 "status": status, "errorToTruthM": error.get("translationM", ""),
                                 "moved": json.dumps(truth["moved"]),
                                 "removed": " ".join(truth["removed"]),
                                 **(counts or {})})
        with open(os.path.join(out, building + ".trials.csv"), "w", newline="") as f:
            fields = ["building", "trial", "room", "pose", "status", "errorToTruthM", "moved",
                      "removed", "tp", "fp", "fn", "uncertainPositive", "unseen"]
            writer = csv.DictWriter(f, fieldnames=fields)
            writer.writeheader()
            writer.writerows(rows_out)
        for pose in ("registered", "truth"):
            t = totals[pose]
            precision, recall = rates(t)
            print(f"{building:9s} {pose:11s} {trials:6d} {reviewed[pose]:9d} {t['tp'] + t['fp']:6d} "
                  f"{t['tp']:6d} {t['fp']:6d} {t['fn']:7d} {t['uncertainPositive']:12d} "
                  f"{t['unseen']:7d} {precision:10.2f} {recall:7.2f}", flush=True)


if __name__ == "__main__":
    main()
