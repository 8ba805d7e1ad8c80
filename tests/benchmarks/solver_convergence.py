#!/usr/bin/env python3
"""The convergence check that chooses the solver settings (docs/performance.md).

Runs the scripted top-down grasp (`grasp trial --object ID --seed S --config C`) on TRAINING
objects only (assets/objects/training_set.yaml: its YCB objects in use, and procedural shapes)
under several physics variants of assets/configs/sim.yaml, and compares every variant with the
first one, the reference: how many trials end with the same status, how many are stable, how far
the pads' total force at the reading moves, and the trials' CPU time.

    python3 tests/benchmarks/solver_convergence.py --grasp build/bin/grasp \\
        --variant ref:solver_iterations=100,articulated_warmstarting=0 \\
        --variant chosen: --variant i30:solver_iterations=30 [--seeds 6] [--procedural 12]

A variant is NAME:KEY=VALUE,... over the `physics:` keys; "NAME:" is sim.yaml as it is. The test
objects are never used here: the choice must not be tuned on them.
"""
import argparse
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
from collections import Counter

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
KINDS = ["box", "cylinder", "sphere", "ellipsoid"]  # the training set's procedural cycle


def training_objects(procedural):
    text = open(os.path.join(ROOT, "assets/objects/training_set.yaml")).read()
    ycb = re.findall(r"- id: (\S+)\n\s+use: true", text)
    return ycb + ["proc_%s_%04d" % (KINDS[i % 4], i) for i in range(procedural)]


def variant_config(spec, folder):
    name, _, sets = spec.partition(":")
    lines = open(os.path.join(ROOT, "assets/configs/sim.yaml")).read().split("\n")
    for assignment in filter(None, sets.split(",")):
        key, value = assignment.split("=")
        hits = [i for i, l in enumerate(lines) if re.match(r"  %s:" % re.escape(key), l)]
        if len(hits) != 1:
            sys.exit("solver_convergence: no physics key '%s' in sim.yaml" % key)
        lines[hits[0]] = "  %s: %s" % (key, value)
    path = os.path.join(folder, name + ".yaml")
    open(path, "w").write("\n".join(lines))
    return name, path


def run(grasp, config, objects, seeds, ycb_dir):
    lines, cpu0 = {}, resource.getrusage(resource.RUSAGE_CHILDREN)
    for obj in objects:
        for seed in range(seeds):
            cmd = [grasp, "trial", "--object", obj, "--seed", str(seed), "--config", config]
            if ycb_dir:
                cmd += ["--ycb-dir", ycb_dir]
            out = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
            lines[(obj, seed)] = json.loads(out.stdout) if out.returncode == 0 else {"status": "error"}
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return lines, (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)


def pad_total(line):
    return sum(line.get("reading", {}).get("pad_sums", [0.0]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--grasp", default=os.path.join(ROOT, "build/bin/grasp"))
    ap.add_argument("--variant", action="append", required=True)
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--procedural", type=int, default=12)
    ap.add_argument("--ycb-dir", default=os.environ.get("GRASP_YCB_DIR"))
    ap.add_argument("--out", help="folder for each variant's trial lines (NAME.jsonl)")
    args = ap.parse_args()
    if not args.ycb_dir:
        sys.exit("solver_convergence: set GRASP_YCB_DIR or --ycb-dir (the training objects' meshes)")
    objects = training_objects(args.procedural)
    with tempfile.TemporaryDirectory() as tmp:
        results = []
        for spec in args.variant:
            name, config = variant_config(spec, tmp)
            lines, cpu = run(args.grasp, config, objects, args.seeds, args.ycb_dir)
            results.append((name, lines, cpu))
            if args.out:
                os.makedirs(args.out, exist_ok=True)
                with open(os.path.join(args.out, name + ".jsonl"), "w") as f:
                    for key in sorted(lines):
                        f.write(json.dumps(dict(lines[key], object=key[0], seed=key[1])) + "\n")
    ref_name, ref, ref_cpu = results[0]
    print("%d training objects x %d seeds = %d scripted grasps; reference: %s"
          % (len(objects), args.seeds, len(ref), ref_name))
    print("%-12s %6s %6s %8s %10s %8s  %s" % ("variant", "same", "stable", "cpu_s", "pad_dev50",
                                             "pad_dev90", "changed (reference -> variant)"))
    for name, lines, cpu in results:
        same = sum(lines[k]["status"] == ref[k]["status"] for k in ref)
        stable = sum(l["status"] == "stable" for l in lines.values())
        dev = sorted(abs(pad_total(lines[k]) - pad_total(ref[k])) / max(pad_total(ref[k]), 1e-9)
                     for k in ref if pad_total(lines[k]) > 0 and pad_total(ref[k]) > 0)
        q = lambda f: dev[int(f * (len(dev) - 1))] if dev else 0.0
        changed = Counter((ref[k]["status"], lines[k]["status"]) for k in ref
                          if lines[k]["status"] != ref[k]["status"])
        print("%-12s %6d %6d %8.1f %10.3f %8.3f  %s" % (name, same, stable, cpu, q(0.5), q(0.9),
              ", ".join("%s->%s %d" % (a, b, n) for (a, b), n in sorted(changed.items()))))


if __name__ == "__main__":
    main()
