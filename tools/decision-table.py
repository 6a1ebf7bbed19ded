#!/usr/bin/env python3
"""The trade-off of registration's decision rule, calibrated on some buildings, tested on others.

Reads the per-trial CSVs that `plumb bench registration --csv FILE` writes (FILE.trials.csv) and,
for each pair of thresholds (minScore, minMargin), prints the share of trials the rule would
register rightly (< 5 cm at the headset and < 1 degree, as the bench counts success) and wrongly, on the training
buildings and on each held-out building. A building is named by its CSV's file name up to the
first '-' (AC20-FZK-Haus-mixed.csv.trials.csv: give --name-parts 3 for 'AC20-FZK-Haus').

  tools/decision-table.py --train apt-mixed.csv.trials.csv lab-mixed.csv.trials.csv \
      --test AC20-FZK-Haus-mixed.csv.trials.csv duplex-mixed.csv.trials.csv

The rule judged is decideStatus's (RegistrationOptions::minScore and minMargin) on the final
score and margin the bench recorded; trials whose search found nothing (score 0) stay refused.
"""
import argparse
import csv
import os


def is_right(row):
    # As the bench counts success: the pose, measured at the headset in the BIM frame (a right
    # pose labelled with an overlapping workspace is right).
    return float(row["t_err_m"]) < 0.05 and float(row["r_err_deg"]) < 1.0


def read(paths):
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            rows += [r for r in csv.DictReader(f) if r["method"] == "plumb"]
    return rows


def rates(rows, min_score, min_margin):
    right = wrong = 0
    for r in rows:
        score, margin = float(r["score"]), float(r["margin"])
        if score <= 0 or score < min_score or margin < min_margin:
            continue
        if is_right(r):
            right += 1
        else:
            wrong += 1
    n = max(1, len(rows))
    return right / n, wrong / n


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train", nargs="+", required=True)
    parser.add_argument("--test", nargs="+", required=True)
    parser.add_argument("--scores", default="0.3,0.4,0.5,0.6")
    parser.add_argument("--margins", default="0.1,0.15,0.2,0.25")
    args = parser.parse_args()
    train = read(args.train)
    tests = {os.path.basename(p).split(".csv")[0]: read([p]) for p in args.test}
    print(f"train: {len(train)} trials; " +
          "; ".join(f"{k}: {len(v)} trials" for k, v in tests.items()))
    header = "minScore minMargin | train right wrong | " + " | ".join(
        f"{k} right wrong" for k in tests)
    print(header)
    for s in [float(x) for x in args.scores.split(",")]:
        for m in [float(x) for x in args.margins.split(",")]:
            ok, bad = rates(train, s, m)
            line = f"{s:8.2f} {m:9.2f} | {ok:11.1%} {bad:5.1%}"
            for rows in tests.values():
                o, b = rates(rows, s, m)
                line += f" | {o:6.1%} {b:5.1%}"
            print(line)


if __name__ == "__main__":
    main()
