#!/usr/bin/env python3
"""Registration's decision rule calibrated on some buildings and tested on the others.

Reads the per-trial CSVs that `plumb bench registration --csv FILE` writes (FILE.trials.csv),
one or more per building, and judges decideStatus's rule (RegistrationOptions::minScore,
minMargin, minExclusiveShare, maxExclusiveRatio, minPlanStructure and minFirmness) again on the
scores each trial recorded:

  registered when score >= minScore, fitness >= minFitness, the plan structure is at least
  minPlanStructure and the firmness at least minFirmness, and either the margin is at
  least minMargin or the disagreement favours the best pose (best_only >= minExclusiveShare
  and runner_up_only <= maxExclusiveRatio x best_only).

Trials in rooms with a twin keep the outcome they had (the twin rule answers those). Right is
as the bench counts success: < 5 cm at the headset and < 1 degree.

For every combination of the candidate thresholds it counts, on the training buildings, the
trials registered right and wrong. It picks the combination with no wrong answer in training
that registers most (ties: the stricter), and prints it with the rates on every training
building and every held-out one, then the trade-off table of the leading combinations.

  tools/decision-table.py --train apt=apt-standard.csv.trials.csv,apt-mixed.csv.trials.csv \\
      lab=lab-standard.csv.trials.csv --test AC20=AC20-standard.csv.trials.csv

A building is NAME=CSV[,CSV...]; keep two versions of one house on the same side.

With --leave-one-out it also chooses the rule again once per building, on all the others (train
and test together), and reports that building with the rule it did not help choose: when the
training buildings have no wrong answer to learn from, this is how a threshold is judged.
"""
import argparse
import csv
import itertools

MIN_FITNESS = 0.25  # RegistrationOptions::minFitness (not calibrated here)


def is_right(row):
    return float(row["t_err_m"]) < 0.05 and float(row["r_err_deg"]) < 1.0


def read_building(spec):
    name, paths = spec.split("=", 1)
    rows = []
    for path in paths.split(","):
        with open(path, newline="") as f:
            rows += [r for r in csv.DictReader(f) if r["method"] == "plumb"]
    return name, rows


def registered(row, rule):
    min_score, min_margin, min_exclusive, max_ratio, min_structure, min_firmness = rule
    if row.get("twin") == "1":
        return row["status"] == "registered"
    score, margin = float(row["score"]), float(row["margin"])
    if score <= 0 or score < min_score or float(row["fitness"]) < MIN_FITNESS:
        return False
    if float(row["plan_structure"]) < min_structure:
        return False
    if float(row.get("firmness", 1.0)) < min_firmness:
        return False
    best_only, runner_only = float(row["best_only"]), float(row["runner_up_only"])
    favours = best_only >= min_exclusive and runner_only <= max_ratio * best_only
    return margin >= min_margin or favours


def rates(rows, rule):
    right = wrong = 0
    for r in rows:
        if not registered(r, rule):
            continue
        if is_right(r):
            right += 1
        else:
            wrong += 1
    n = max(1, len(rows))
    return right / n, wrong / n


def pooled(rule, buildings):
    """Mean right over the buildings (each weighs the same, whatever its trials), worst wrong."""
    per = [rates(rows, rule) for rows in buildings.values()]
    return (sum(p[0] for p in per) / len(per), max(p[1] for p in per))


def choose(scored):
    """Most registered right without a wrong answer; ties go to the stricter rule."""
    safe = [s for s in scored if s[2] == 0]
    safe.sort(key=lambda s: (-s[1], -s[0][0], -s[0][1], -s[0][2], s[0][3], -s[0][4], -s[0][5]))
    return safe[0][0] if safe else min(scored, key=lambda s: (s[2], -s[1]))[0]


def leave_one_out(buildings, rules):
    print("\nleave one building out (the rule chosen on the others; that building's rates):")
    right = wrong = 0.0
    for name, rows in buildings.items():
        others = {k: v for k, v in buildings.items() if k != name}
        rule = choose([(r, *pooled(r, others)) for r in rules])
        ok, bad = rates(rows, rule)
        right, wrong = right + ok, wrong + bad
        print(f"  {name:14} rule {rule}  right {ok:6.1%}  wrong {bad:5.1%}")
    n = max(1, len(buildings))
    print(f"  mean over buildings: right {right / n:6.1%}  wrong {wrong / n:5.1%}")


def floats(text):
    return [float(x) for x in text.split(",")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train", nargs="+", required=True, metavar="NAME=CSV[,CSV]")
    parser.add_argument("--test", nargs="+", required=True, metavar="NAME=CSV[,CSV]")
    parser.add_argument("--scores", default="0.5,0.55,0.6,0.65,0.7,0.75,0.8")
    parser.add_argument("--margins", default="0.05,0.1,0.15,0.2,0.3")
    parser.add_argument("--exclusive", default="0.01,0.02,0.03,0.05,0.08,1")
    parser.add_argument("--ratios", default="0.1,0.25,0.5")
    parser.add_argument("--structures", default="0,0.02,0.04,0.06,0.08")
    parser.add_argument("--firmness", default="0")
    parser.add_argument("--rows", type=int, default=12, help="trade-off rows printed")
    parser.add_argument("--leave-one-out", action="store_true",
                        help="also choose the rule once per building on all the others")
    parser.add_argument("--rule", help="also report this rule (minScore,minMargin,"
                        "minExclusiveShare,maxExclusiveRatio,minPlanStructure,minFirmness) per "
                        "building and CSV")
    args = parser.parse_args()
    train = dict(read_building(s) for s in args.train)
    test = dict(read_building(s) for s in args.test)
    rules = list(itertools.product(floats(args.scores), floats(args.margins),
                                   floats(args.exclusive), floats(args.ratios),
                                   floats(args.structures), floats(args.firmness)))

    scored = [(rule, *pooled(rule, train)) for rule in rules]
    chosen = choose(scored)
    print("trials: " + ", ".join(f"{k} {len(v)}" for k, v in {**train, **test}.items()))
    print("chosen on the training buildings (minScore, minMargin, minExclusiveShare, "
          f"maxExclusiveRatio, minPlanStructure, minFirmness): {chosen}")
    for label, buildings in (("train", train), ("held out", test)):
        for name, rows in buildings.items():
            ok, bad = rates(rows, chosen)
            print(f"  {label:8} {name:14} right {ok:6.1%}  wrong {bad:5.1%}")
    if args.rule:
        rule = tuple(floats(args.rule))
        print(f"\nthe rule {rule}, per building and CSV:")
        for spec in args.train + args.test:
            name, paths = spec.split("=", 1)
            for path in paths.split(","):
                _, rows = read_building(f"{name}={path}")
                ok, bad = rates(rows, rule)
                print(f"  {name:14} {path:40} {len(rows):3} trials  right {ok:6.1%}  wrong {bad:5.1%}")
    if args.leave_one_out:
        leave_one_out({**train, **test}, rules)
    print("\ntrade-off (train: mean right over buildings, worst wrong; then each held-out one)")
    print("minScore minMargin minExcl ratio struct  firm | train right worst-wrong | " +
          " | ".join(f"{k} right wrong" for k in test))
    leading = sorted(scored, key=lambda s: (s[2], -s[1]))[:args.rows]
    for rule, ok, bad in leading:
        line = (f"{rule[0]:8.2f} {rule[1]:9.2f} {rule[2]:7.2f} {rule[3]:5.2f} {rule[4]:6.2f} "
                f"{rule[5]:5.2f} | "
                f"{ok:11.1%} {bad:11.1%}")
        for rows in test.values():
            o, b = rates(rows, rule)
            line += f" | {o:6.1%} {b:5.1%}"
        print(line)


if __name__ == "__main__":
    main()
