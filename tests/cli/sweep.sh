#!/usr/bin/env bash
# `grasp sweep` (issue 27): the models trained once, then the test trials at every level of the
# config's sweep block. The run is a copy of the shared small run (tests/cli/train_small_run.sh),
# swept with the same config (tests/cli/small_reproduce.yaml: two levels, 0 and 10 mm / 2 deg, on
# four test objects), so the training stages are resumed and only the levels' trials run. Checks:
#
# 1. nothing of the small run runs again; each level has its trials (the same keys and seeds at
#    every level, stamped with the level's own config hash, and differing from level to level),
#    its run.json and its summary (the one `grasp summarize` writes of the level's trials);
#    sweep.json lists the levels with their figures; stdout has the table; the sweep page, its
#    figure and each level's report are written;
# 2. a rerun resumes: no trial runs again, sweep.json is the same bytes;
# 3. shards and merge: two shards of a smaller sweep (the config's sweep block edited, which the
#    config hash leaves out) in copies of the trained run, their level logs merged as the Slurm
#    merge job does (experiments/slurm/reproduce_array.sh --sweep) and `grasp sweep` on the
#    merged folder: nothing runs, and each level's trials.jsonl is the one-machine sweep's lines
#    of those keys;
# 4. bad input (an empty level list, a negative standard deviation, an unknown key or object, a
#    level folder of another level) is refused with status 2 and a message naming it, before any
#    work;
# 5. with Chromium installed, the sweep page in headless Chromium (tests/browser/check_report.py):
#    every image loads, no script error, no broken link, the figure not cut off.
#
# Usage: bash tests/cli/sweep.sh path/to/grasp path/to/small_run   (from the source tree; ctest
# does this, after its fixture small_run). Skipped (exit 77) without GRASP_YCB_DIR, like the
# other tests that resume the small run.
set -u
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"
skip_without_ycb
make_tmp sweep

run=$TMP/run
copy_small_run "$run"
started=$SECONDS
"$GRASP" sweep --config "$SMALL_CONFIG" --jobs "$(nproc)" --progress none --out "$run" \
  >"$TMP/sweep.out" 2>"$TMP/sweep.err" || { fail "grasp sweep failed:"; cat "$TMP/sweep.err"; exit 1; }
echo "ok   grasp sweep on the small run in $((SECONDS - started)) s"

# 1. The training stages and the test stage were not run again.
for log in exploration.log.jsonl experience.log.jsonl trials.log.jsonl; do
  cmp -s "$SMALL_RUN/$log" "$run/$log" || fail "the sweep changed the small run's $log"
done
python3 - "$run" "$SMALL_RUN" "$TMP/sweep.out" <<'PY' || fail "the sweep's files are not as expected"
import json, os, sys
run, small, stdout = sys.argv[1:]
sweep = json.load(open(f"{run}/sweep.json"))
assert sweep["schema"] == "grasp-sweep/1", sweep["schema"]
names = [level["name"] for level in sweep["levels"]]
assert names == ["cal_0mm_0deg", "cal_10mm_2deg"], names
small_lines = {json.loads(l)["key"]: json.loads(l) for l in open(f"{small}/trials.jsonl")}
keys, bodies, adapted = None, [], 0
table = open(stdout).read().splitlines()
assert table[0].split()[:5] == ["level", "without", "with", "random", "oracle"], table[0]
for level, row in zip(sweep["levels"], table[1:]):
    folder = f"{run}/sweep/{level['name']}"
    assert level["summary"] == f"sweep/{level['name']}/summary.json", level["summary"]
    hash_ = json.load(open(f"{folder}/run.json"))["config_hash"]
    assert level["config_hash"] == hash_ and hash_ != json.load(open(f"{run}/run.json"))["config_hash"]
    lines = [json.loads(l) for l in open(f"{folder}/trials.jsonl")]
    assert all(l["config_hash"] == hash_ for l in lines), "a line of another hash"
    if keys is None:
        keys = [l["key"] for l in lines]
    assert [l["key"] for l in lines] == keys, "levels with different keys"
    # The test stage's seeds: the same trial keys and seeds as the small run's test trials.
    assert all(l["seed"] == small_lines[l["key"]]["seed"] for l in lines), "another seed"
    bodies.append([{k: v for k, v in l.items() if k != "config_hash"} for l in lines])
    f = level["figures"]
    assert f["without"]["n"] == len(lines) == level["num_counted"], (f["without"], len(lines))
    # The small config lists the random row: every line has it, so every level has its figure;
    # count the levels where it acted on some trial (not lifted at once: actions, or a stop
    # other than the estimate's gate).
    assert f["random"] is not None and all("random" in l.get("methods", {}) for l in lines), \
        (level["name"], f)
    adapted += any(l["methods"]["random"].get("iterations") or
                   l["methods"]["random"].get("stop") not in ("stable", None) for l in lines)
    summary = json.load(open(f"{folder}/summary.json"))
    assert f["with"]["stable"] == summary["table1"]["with"]["total"]["stable"]
    assert row.split()[0] == level["name"] and f"{f['with']['stable']}/{f['with']['n']}" in row, row
    assert os.path.getsize(f"{folder}/report/report.html") > 0
assert keys == ["002_master_chef_can#000", "007_tuna_fish_can#000", "009_gelatin_box#000",
                "036_wood_block#000"], keys
assert adapted, ("no trial of the sweep adapted, so no random figure: give the small config's "
                 "sweep an object whose initial estimate is below its threshold at some level")
assert bodies[0] != bodies[1], "the two levels gave the same trial lines"
for name in ("sweep.html", "sweep.png"):
    assert os.path.getsize(f"{run}/report/{name}") > 0, name
print(f"ok   {len(names)} levels of {len(keys)} trials each, same keys and seeds, own hashes; "
      "sweep.json, the table, the sweep page and the level reports")
PY
for level in cal_0mm_0deg cal_10mm_2deg; do
  "$GRASP" summarize "$run/sweep/$level/trials.jsonl" --out "$TMP/$level.json" >/dev/null 2>&1 ||
    fail "grasp summarize of $level failed"
  cmp -s "$TMP/$level.json" "$run/sweep/$level/summary.json" ||
    fail "$level/summary.json is not what grasp summarize writes of its trials"
done

# 2. A rerun resumes: nothing runs again.
cp "$run/sweep.json" "$TMP/sweep.json.before"
cp "$run/sweep/cal_10mm_2deg/trials.log.jsonl" "$TMP/log.before"
"$GRASP" sweep --config "$SMALL_CONFIG" --jobs "$(nproc)" --progress none --out "$run" \
  >/dev/null 2>"$TMP/rerun.err" || { fail "rerunning grasp sweep failed:"; cat "$TMP/rerun.err"; }
if cmp -s "$TMP/log.before" "$run/sweep/cal_10mm_2deg/trials.log.jsonl" &&
   cmp -s "$TMP/sweep.json.before" "$run/sweep.json"; then
  echo "ok   a rerun resumes every level: no trial ran again, sweep.json the same bytes"
else
  fail "a rerun ran trials again or changed sweep.json"
fi

# 3. Two shards of a smaller sweep, merged as the Slurm merge job does.
sed 's/^  objects: .*/  objects: [007_tuna_fish_can, 009_gelatin_box]/' "$SMALL_CONFIG" >"$TMP/two.yaml"
grep -q '^  objects: \[007_tuna_fish_can, 009_gelatin_box\]$' "$TMP/two.yaml" ||
  { fail "could not narrow the sweep's objects in a copy of $SMALL_CONFIG"; exit 1; }
trained=(exploration.jsonl prototypes.json experience.jsonl stability_model.json predictor.json
         naive_predictor.json residual_predictor.json vision_stability_model.json turn_detector.json training_report.json
         run.json)
for dest in shard0 shard1 merged; do
  mkdir -p "$TMP/$dest"
  for f in "${trained[@]}"; do cp "$SMALL_RUN/$f" "$TMP/$dest/"; done
done
for i in 0 1; do
  "$GRASP" sweep --config "$TMP/two.yaml" --shard "$i/2" --jobs "$(nproc)" --progress none \
    --out "$TMP/shard$i" >/dev/null 2>"$TMP/shard$i.err" ||
    { fail "grasp sweep --shard $i/2 failed:"; cat "$TMP/shard$i.err"; }
done
for level in cal_0mm_0deg cal_10mm_2deg; do
  mkdir -p "$TMP/merged/sweep/$level"
  "$GRASP" merge --out "$TMP/merged/sweep/$level/trials.log.jsonl" \
    "$TMP"/shard*/sweep/"$level"/trials.log.jsonl 2>"$TMP/merge.err" ||
    { fail "grasp merge of $level's shard logs failed:"; cat "$TMP/merge.err"; }
done
"$GRASP" sweep --config "$TMP/two.yaml" --jobs "$(nproc)" --progress none --out "$TMP/merged" \
  >/dev/null 2>"$TMP/merged.err" || { fail "grasp sweep on the merged folder failed:"; cat "$TMP/merged.err"; }
merged_ok=1
for level in cal_0mm_0deg cal_10mm_2deg; do
  grep -E '"key":"(007_tuna_fish_can|009_gelatin_box)#' "$run/sweep/$level/trials.jsonl" >"$TMP/expected.jsonl"
  cmp -s "$TMP/expected.jsonl" "$TMP/merged/sweep/$level/trials.jsonl" || { merged_ok=0;
    fail "$level: the merged shards' trials.jsonl differs from the one-machine sweep's lines"; }
  if grep -q '"timing"' "$TMP/merged/sweep/$level/trials.log.jsonl"; then
    merged_ok=0; fail "$level: grasp sweep on the merged folder ran trials again"
  fi
done
(( merged_ok )) && [ -s "$TMP/merged/sweep.json" ] && [ -s "$TMP/merged/report/sweep.html" ] &&
  echo "ok   shards 0/2 and 1/2 merged: each level's lines are the one-machine sweep's, nothing reran"

# 4. Bad input: status 2, one error line naming the problem, no training and no level folder.
expect_bad_sweep() {  # expect_bad_sweep NEEDLE SWEEP_BLOCK_LINES...
  local needle=$1; shift
  { sed '/^sweep:/,$d' "$SMALL_CONFIG"; echo "sweep:"; printf '  %s\n' "$@"; } >"$TMP/bad.yaml"
  rm -rf "$TMP/bad"
  "$GRASP" sweep --config "$TMP/bad.yaml" --progress none --out "$TMP/bad" >"$TMP/bad.out" 2>"$TMP/bad.err"
  local s=$?
  if (( s == 2 )) && grep -q "^grasp: error: .*$needle" "$TMP/bad.err" && [ ! -s "$TMP/bad.out" ] &&
     [ ! -e "$TMP/bad/exploration.log.jsonl" ]; then
    echo "ok   $(tail -n 1 "$TMP/bad.err")"
  else
    fail "grasp sweep with sweep: $*: status $s, want 2, an error naming '$needle' and no work:"
    cat "$TMP/bad.err"
  fi
}
expect_bad_sweep "sweep.calibration_levels is empty" "calibration_levels: []"
expect_bad_sweep "sweep.calibration_levels\[1\].translation_stddev_m = -0.01: must be a finite value >= 0" \
  "calibration_levels: [[0, 0], [-0.01, 2]]"
expect_bad_sweep "unknown key 'sweep.level'" "level: [0, 0]"
expect_bad_sweep "sweep.objects: '065-a_cups' is not a test object" "objects: [065-a_cups]"
# A level's folder that holds another level's run (its run.json and log) is refused.
cp "$run/sweep/cal_0mm_0deg/run.json" "$run/sweep/cal_10mm_2deg/run.json"
"$GRASP" sweep --config "$SMALL_CONFIG" --progress none --out "$run" >/dev/null 2>"$TMP/other.err"
s=$?
if (( s == 2 )) && grep -q "^grasp: error: .*cal_10mm_2deg/run.json: this folder holds a run of config hash" "$TMP/other.err"; then
  echo "ok   $(tail -n 1 "$TMP/other.err")"
else
  fail "a level folder of another level's hash: status $s, want 2:"; cat "$TMP/other.err"
fi

# 5. The sweep page in a browser, when there is one.
CHROMIUM=${CHROMIUM:-$(command -v chromium || true)}
python=""
for candidate in ${GRASP_PYTHON:-} python3 /usr/bin/python3; do
  if "$candidate" -c 'import matplotlib' >/dev/null 2>&1; then python=$candidate; break; fi
done
if [ -n "$CHROMIUM" ] && [ -x "$CHROMIUM" ] && [ -n "$python" ]; then
  "$python" "$SOURCE_DIR/tests/browser/check_report.py" --chromium "$CHROMIUM" --root "$run" \
    --page report/sweep.html >"$TMP/browser.out" 2>&1
  status=$?
  if (( status == 0 )); then
    echo "ok   report/sweep.html in Chromium: every image loads, no script error, no broken link, the figure not cut off"
  else
    fail "report/sweep.html in Chromium: check status $status:"; cat "$TMP/browser.out"
  fi
else
  echo "note chromium (or a python3 with matplotlib) is not installed: the browser check of the sweep page is skipped"
fi

finish "sweep checks"
