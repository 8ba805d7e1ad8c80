#!/usr/bin/env python3
"""The figures of docs/test_lift.md that no summary holds, from run folders' own files.

    python3 experiments/report/test_lift_figures.py RUN [RUN ...]

For each run (a `grasp reproduce --out` folder) and pooled over them:
  - the share of training grasps whose lift test held, by how far the same grasp turned in its
    test lift (experience.jsonl: test_lift.truth.rotation_deg against label0): why 3 degrees;
  - how often the wrist's lever (z's com_y_m) has the sign of the centre of mass's true side, on
    the training rotations;
  - per test-lift row, the grasps it broke and rescued against "without" (trials.jsonl), and how;
  - an offline check, not part of the pipeline: a ridge logistic regression of label0 (did the
    full lift hold) on the test lift's z with its magnitudes, trained on the training objects not
    held out (training_report.json's held_out_objects) and scored by ROC AUC on the held-out ones.
Needs numpy (Debian's python3-numpy).
"""
import collections
import json
import sys

import numpy as np

ROWS = ("test_lift", "test_lift_halfway", "test_lift_random")
BINS = ((0, 1), (1, 2), (2, 3), (3, 5), (5, 8), (8, 15), (15, 1e9))


def lines(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def with_magnitudes(z):
    """TurnInputsOf(z, kWithMagnitudes) (libgrasp/src/regrasp/test_lift.cc)."""
    z = np.asarray(z, dtype=float)
    pads = (len(z) - 10) // 7
    extra = [abs(z[k * 7 + i]) for k in range(pads) for i in range(2, 7)]
    extra += [abs(z[pads * 7 + i]) for i in (0, 1, 3, 4, 5, 7, 8, 9)]
    return np.concatenate([z, extra])


def auc(score, positive):
    order = np.argsort(score, kind="stable")
    rank = np.empty(len(score))
    rank[order] = np.arange(1, len(score) + 1)
    n1 = positive.sum()
    n0 = len(positive) - n1
    return (rank[positive].sum() - n1 * (n1 + 1) / 2) / (n1 * n0)


def held_out_auc(run):
    held = set(json.load(open(f"{run}/training_report.json"))["held_out_objects"])
    X, y, test = [], [], []
    for d in lines(f"{run}/experience.jsonl"):
        t = d.get("test_lift")
        if not t or d.get("label0") not in ("stable", "slipped", "dropped"):
            continue
        X.append(with_magnitudes(t["z"]))
        y.append(d["label0"] == "stable")
        test.append(d["object"] in held)
    X, y, test = np.array(X), np.array(y), np.array(test)
    mean, std = X[~test].mean(0), X[~test].std(0) + 1e-9
    A = np.c_[np.ones(len(X)), (X - mean) / std]
    w = np.zeros(A.shape[1])
    for _ in range(300):  # gradient steps on the mean log loss + 0.01/2 |w|^2 (no bias penalty)
        p = 1 / (1 + np.exp(-A[~test] @ w))
        w -= 0.5 * (A[~test].T @ (p - y[~test]) / (~test).sum() + 1e-2 * np.r_[0, w[1:]])
    p = 1 / (1 + np.exp(-A[test] @ w))
    return auc(p, y[test]), int(test.sum()), int((~y[test]).sum())


def main(runs):
    held_by_bin = collections.defaultdict(lambda: [0, 0])
    lever = [0, 0]
    for run in runs:
        for d in lines(f"{run}/experience.jsonl"):
            t = d.get("test_lift")
            if not t or d.get("label0") is None:
                continue
            deg = t["truth"]["rotation_deg"]
            b = next(b for b in BINS if b[0] <= deg < b[1])
            held_by_bin[b][0] += d["label0"] == "stable"
            held_by_bin[b][1] += 1
            com_y = t["z"][-2]
            if t["truth"]["label"] == "rotation" and com_y != 0:
                lever[0] += (1 if com_y > 0 else -1) == t["truth"]["com_side"]
                lever[1] += 1
    print("lift test held, by the test lift's turn (training grasps):")
    for b in BINS:
        held, n = held_by_bin[b]
        print(f"  {b[0]:>2}-{b[1] if b[1] < 1e9 else 'inf':<4} deg  {held:4d}/{n:<4d}"
              f" {held / n if n else float('nan'):.2f}")
    print(f"lever's sign = the centre of mass's side on training rotations: {lever[0]}/{lever[1]}")
    for row in ROWS:
        broken, rescued = collections.Counter(), collections.Counter()
        for run in runs:
            for d in lines(f"{run}/trials.jsonl"):
                if d.get("status") != "ok" or row not in d.get("methods", {}):
                    continue
                r = d["methods"][row]
                held, now = d["without"]["outcome"] == "stable", r["outcome"] == "stable"
                moved = any("move_m" in t for t in r["test_lifts"])
                if held and not now:
                    if any(not t["truth"]["held"] for t in r["test_lifts"]):
                        how = "dropped in a test lift" + (" after a regrasp" if moved else "")
                    elif r["outcome"] == "no_contact":
                        how = "the regrasp closed on nothing"
                    else:
                        how = ("regrasped, " if moved else "no regrasp, ") + "the lift: " + \
                            r["outcome"] + "/" + r.get("anatomy", {}).get("category", "?")
                    broken[how] += 1
                if now and not held:
                    rescued["regrasped" if moved else "no regrasp"] += 1
        print(f"{row}: broke {sum(broken.values())}, rescued {sum(rescued.values())}")
        for how, n in broken.most_common():
            print(f"  broken {n:3d}  {how}")
        for how, n in rescued.most_common():
            print(f"  rescued {n:3d}  {how}")
    for run in runs:
        a, n, failures = held_out_auc(run)
        print(f"{run}: p(lift holds | test lift), offline ridge logistic regression: held-out AUC "
              f"{a:.3f} on {n} test lifts ({failures} failures)")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
