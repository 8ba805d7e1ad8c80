#!/usr/bin/env python3
"""Splits a `perf record --call-graph dwarf` profile of the grasp program into cost categories.

    perf record -e cpu-clock -F 999 --call-graph dwarf,16384 -o trial.data \
        build/bin/grasp trial --object 003_cracker_box --seed 7
    perf script -i trial.data -F comm,tid,ip,sym,dso | tests/benchmarks/perf_split.py
    perf script -i run.data -F comm,tid,ip,sym,dso | tests/benchmarks/perf_split.py --by-stage

--by-stage splits the samples of a `grasp reproduce` run by its stage (the pipeline function on
the stack) first, and prints one column per stage; samples of other programs (the Python report)
get their own column, named after the program.

Each sample is put into the first category whose rule matches its call stack (rules below, in
order): a sample inside the tactile sensor counts as tactile even when its leaf is a Bullet ray
test, and a sample of the physics step is split by the part of Bullet's step it is in. Prints a
Markdown table (share of all samples of the process, samples). docs/performance.md uses it.
"""
import re
import sys
from collections import Counter

# (category, regex) pairs. A regex is matched at the start of a frame's function name (its
# arguments cut off) or, for "dso:" rules, searched in the frame's library; a sample gets the first
# category any frame of its stack matches. Order matters: a Bullet ray test inside the tactile
# sensor counts as tactile, a solve inside the physics step as the solver.
NS = r"grasp::(sim::|cli::)?(anon::)?"
ANY_RULES = [
    ("tactile pads (sim/src/tactile)", NS + r"Tactile(Sensor|RayTarget)"),
    ("rendering (OSMesa, sim/src/render)",
     NS + r"(DepthCamera|Renderer|RenderScene|GlContext|RenderSnapshot|DrawScene|TakeSnapshot)"),
    ("rendering (OSMesa, sim/src/render)", r"dso:OSMesa|libgallium|swrast|libLLVM|libGL"),
    ("PNG files", NS + r"(WritePng|ReadPng)"),
    ("PNG files", r"dso:libpng|libz\.so"),
    ("object loading (meshes, manifest)",
     NS + r"(ObjectLibrary::Load|LoadVisualMesh|LoadYcb|YcbManifest|Import\b|MergeMeshes)"),
    ("object loading (meshes, manifest)", r"dso:libassimp"),
    ("planner, perception (libgrasp)",
     NS + r"(GraspPlanner|PrototypeDictionary|PointCloud|PointGrid|DepthImage|DepthFreeSpace"
     r"|SegmentSupportPlane|VoxelDownsample|CandidateGrasp|HandGeometry|EstimateNormals)"),
    ("method: KLR, predictor, adapter (libgrasp)",
     NS + r"(Klr|KernelLogistic|StabilityEstimator|StabilityModel|TactilePredictor|GraspAdapter"
     r"|NaivePredictor|PrototypeLearner|EvaluatePrediction|TrainStability|FitPredictor)"),
    ("hand hooks: torsional friction, springs (sim/src/hand)",
     NS + r"Hand::(SizeTorsionalFriction|PreStep)"),
    ("world hooks: health, table penetration (sim/src/world)",
     NS + r"World::(CheckHealth|TrackTablePenetration)"),
    ("Bullet collision detection",
     r"\w+::(performDiscreteCollisionDetection|updateAabbs|computeOverlappingPairs)"
     r"|btCollisionDispatcher::"),
    ("Bullet constraint solver",
     r"\w+::solveConstraints|btMultiBodyConstraintSolver::|btSequentialImpulseConstraintSolver::"
     r"|" + NS + r"internal::JointSpaceConstraint"),
    ("Bullet multibody dynamics, integration",
     r"btMultiBodyDynamicsWorld::|btDiscreteDynamicsWorld::|btMultiBody::"),
    ("JSON (nlohmann)", r"nlohmann::"),
]

# Stages of `grasp reproduce` (experiments/src), by the function on the stack; first match wins.
STAGE_RULES = [
    ("exploration", NS + r"ExplorationTrial"),
    ("experience", NS + r"ExperienceTrial"),
    ("test: method rows (with and the others)", NS + r"(RunRow|OracleRow)"),
    ("test: plan, grasp, without", NS + r"PairedTrial"),
]


def split_frame(frame):
    """'symbol (dso)' -> (function name without arguments, dso)."""
    symbol, _, dso = frame.rpartition(" (")
    if not symbol:
        symbol, dso = frame, ""
    symbol = symbol.replace("(anonymous namespace)", "anon")
    return symbol.split("(")[0], dso


def first_match(rules, stack):
    frames = [split_frame(f) for f in stack]
    for name, pattern in rules:
        if pattern.startswith("dso:"):
            rx = re.compile(pattern[4:])
            if any(rx.search(dso) for _, dso in frames):
                return name
        else:
            rx = re.compile(pattern)
            if any(rx.match(function) for function, _ in frames):
                return name
    return None


def stage_of(comm, stack):
    stage = first_match(STAGE_RULES, stack)
    if stage:
        return stage
    return "rest of grasp" if comm.startswith("grasp") else "other programs (Python report)"


def categorize(stack):
    name = first_match(ANY_RULES, stack)
    if name:
        return name
    leaf = stack[0] if stack else "?"
    # A stack that dwarf unwinding cut short inside Bullet: its library says which part.
    if "libBulletCollision" in leaf:
        return "Bullet collision detection"
    if "libBulletDynamics" in leaf:
        return "Bullet constraint solver"
    if "python" in leaf or "libpython" in leaf:
        return "Python"
    if "libc.so" in leaf or "libstdc++" in leaf or "ld-linux" in leaf:
        return "other: libc, libstdc++ (allocation, start-up)"
    if "[kernel" in leaf or "[unknown]" in leaf:
        return "other: kernel, unknown"
    return "other: rest of the program"


def samples(lines):
    stack, header = [], None
    for line in lines:
        line = line.rstrip("\n")
        if not line.strip():
            if header is not None:
                yield header, stack
            stack, header = [], None
            continue
        if not line.startswith((" ", "\t")):
            header = line.split()[0] if line.split() else "?"
            continue
        parts = line.strip().split(None, 1)
        stack.append(parts[1] if len(parts) > 1 else parts[0])
    if header is not None:
        yield header, stack


def main():
    by_stage = "--by-stage" in sys.argv[1:]
    counts = Counter()
    stages = Counter()
    total = 0
    for comm, stack in samples(sys.stdin):
        if not by_stage and not comm.startswith("grasp"):
            continue
        stage = stage_of(comm, stack) if by_stage else "all"
        counts[(stage, categorize(stack))] += 1
        stages[stage] += 1
        total += 1
    columns = [name for name, _ in stages.most_common()]
    categories = Counter()
    for (stage, name), n in counts.items():
        categories[name] += n
    if not by_stage:
        print("| cost | share | samples |\n|---|---:|---:|")
        for name, n in categories.most_common():
            print(f"| {name} | {100.0 * n / max(total, 1):.1f}% | {n} |")
        print(f"| total | 100% | {total} |")
        return
    # One column per stage: the share of all samples, so that every cell adds up to 100%.
    print("| cost | " + " | ".join(columns) + " | all |")
    print("|---|" + "---:|" * (len(columns) + 1))
    for name, n in categories.most_common():
        cells = [f"{100.0 * counts[(stage, name)] / total:.1f}%" for stage in columns]
        print(f"| {name} | " + " | ".join(cells) + f" | {100.0 * n / total:.1f}% |")
    cells = [f"{100.0 * stages[stage] / total:.1f}%" for stage in columns]
    print("| total | " + " | ".join(cells) + f" | 100% ({total} samples) |")


if __name__ == "__main__":
    main()
