#!/usr/bin/env bash
# `grasp replay` (issue 15): a trial of a finished run, rerun from the run's saved models and
# settings, prints the same line as the run's trials.jsonl. The run is a copy of the shared small
# run (tests/cli/train_small_run.sh: tests/cli/small_reproduce.yaml, baselines on, the 42 test
# objects), resumed with a copy of its config so that its run.json names a file this test may
# edit (every stage is done: nothing runs). A trial that executed corrections is replayed with
# its snapshot sheet and readings, and its line compared byte for byte with the canonical one. A
# key the run does not have, and a run whose config was edited since, are refused as bad input
# (status 2); `grasp summarize` takes the run's stable threshold from its run.json, or from
# --stable-threshold, and without either refuses. `grasp validate-planner`'s default row must
# give the experience stage's outcomes. A line changed by one byte fails `grasp replay` and the
# snapshot stage of `grasp reproduce`.
#
# Usage: bash tests/cli/replay.sh path/to/grasp path/to/small_run   (from the source tree; ctest
# does this, after its fixture small_run). Skipped (exit 77) without GRASP_YCB_DIR, like
# kill_resume.sh.
set -u
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"
skip_without_ycb
make_tmp replay

cp "$SMALL_CONFIG" "$TMP/small.yaml"
threshold=$(sed -n 's/.*stable_threshold: \([0-9.]*\).*/\1/p' "$TMP/small.yaml")
[ -n "$threshold" ] || { fail "no adaption.stable_threshold in $SMALL_CONFIG"; exit 1; }
copy_small_run "$TMP/run"
"$GRASP" reproduce --config "$TMP/small.yaml" --jobs 2 --progress none \
  --out "$TMP/run" >"$TMP/run.out" 2>"$TMP/run.err" || { fail "resuming the run failed:"; cat "$TMP/run.err"; exit 1; }
python3 -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))["config_file"] != sys.argv[2])' \
  "$TMP/run/run.json" "$TMP/small.yaml" || fail "run.json does not name the resumed run's config"
cmp -s "$SMALL_RUN/trials.log.jsonl" "$TMP/run/trials.log.jsonl" ||
  fail "resuming the small run ran test trials again"

# The first trial whose "with" branch executed corrections, else the first whose other method
# row did (the "with" branch stops without acting when it predicts no action to improve the
# grasp); the row is printed after the key: "with" or the other row's name.
read -r key branch < <(python3 -c 'import json,sys
trials = [json.loads(line) for line in open(sys.argv[1])]
def corrected(branch): return bool(branch and branch.get("iterations"))
hit = next(((t["key"], "with") for t in trials if corrected(t["with"])), None) or next(
    ((t["key"], name) for t in trials
     for name, row in sorted(t.get("methods", {}).items()) if corrected(row)), None)
print(*hit) if hit else print()' "$TMP/run/trials.jsonl")
[ -n "$key" ] || { fail "no trial of the run executed a correction: nothing to replay (raise" \
  "adaption.stable_threshold in $SMALL_CONFIG above a few trials' initial p)"; exit 1; }
echo "replaying $key (corrections in its $branch row)"

"$GRASP" replay --out "$TMP/run" --key "$key" --snapshots "$TMP/sheet" --dump-tactile "$TMP/tactile" \
  >"$TMP/replay.out" 2>"$TMP/replay.err"
status=$?
(( status == 0 )) || { fail "grasp replay: exit status $status"; cat "$TMP/replay.err"; }
grep -F "\"key\":\"$key\"" "$TMP/run/trials.jsonl" >"$TMP/canonical.line"
if cmp -s "$TMP/canonical.line" "$TMP/replay.out"; then
  echo "ok   the replayed line is byte-identical to the trial's line in trials.jsonl"
else
  fail "the replayed line differs from trials.jsonl's:"; diff "$TMP/canonical.line" "$TMP/replay.out"
fi
[ -s "$TMP/sheet/sheet.png" ] && echo "ok   snapshot sheet written" || fail "no $TMP/sheet/sheet.png"
ls "$TMP/sheet" | grep -q '_initial_closeup.png$' && echo "ok   a close-up of the initial grasp" ||
  fail "no close-up of the initial grasp in the sheet's folder"
if [ "$branch" = with ]; then
  ls "$TMP/sheet" | grep -q '_correction1.png$' && echo "ok   a panel per correction" ||
    fail "no correction panel in the sheet's folder"
fi
[ -s "$TMP/tactile/0_initial.png" ] && [ -s "$TMP/tactile/0_initial.txt" ] &&
  echo "ok   readings dumped" || fail "no initial reading in $TMP/tactile"

# expect_bad_input NEEDLE ARGS...: grasp ARGS exits 2 with an error line naming NEEDLE.
expect_bad_input() {
  local needle=$1; shift
  "$GRASP" "$@" >"$TMP/bad.out" 2>"$TMP/bad.err"
  local s=$?
  if (( s == 2 )) && grep -q "^grasp: error: .*$needle" "$TMP/bad.err" && [ ! -s "$TMP/bad.out" ]; then
    echo "ok   $(tail -n 1 "$TMP/bad.err")"
  else
    fail "grasp $*: status $s, want 2 and an error naming '$needle':"; cat "$TMP/bad.err"
  fi
}
expect_bad_input "not a test trial of this run" replay --out "$TMP/run" --key "999_no_such#000"

# grasp validate-planner (docs/planner.md): its "default" row plans with the run's own settings
# on the held-out training objects from the experience trials' seeds, so it must give the
# experience stage's outcome for every one of them.
"$GRASP" validate-planner --config "$TMP/small.yaml" --out "$TMP/run" --rows default --jobs 2 \
  --progress none >"$TMP/validate.out" 2>"$TMP/validate.err" ||
  { fail "grasp validate-planner failed:"; cat "$TMP/validate.err"; }
python3 - "$TMP/run" <<'PY' && echo "ok   validate-planner's default row is the experience stage's" || fail "validate-planner's default row differs from the experience stage"
import json, sys
run = sys.argv[1]
held = set(json.load(open(run + "/training_report.json"))["held_out_objects"])
experience = {}
for line in open(run + "/experience.jsonl"):
    e = json.loads(line)
    if e["object"] in held:
        experience[e["key"]] = e.get("label0", "no_grasp_planned")
validation = {json.loads(l)["key"]: json.loads(l)["outcome"] for l in open(run + "/validation_default.jsonl")}
row = json.load(open(run + "/planner_validation.json"))["rows"][0]
stable = sum(o == "stable" for o in experience.values())
print("held-out planned grasps:", len(experience), "stable:", stable, "row:", row)
sys.exit(0 if experience and validation == experience and row["stable"] == stable else 1)
PY
expect_bad_input "--rows: no setting 'K=0'" validate-planner --config "$TMP/small.yaml" \
  --out "$TMP/run" --rows K=0 --progress none
# grasp summarize takes the run's stable threshold from run.json beside the trials, else a flag.
# The stage files go along: summarize reads the held-out and exploration counts from beside the
# trials, and the two summaries are compared byte for byte.
mkdir -p "$TMP/elsewhere" && cp "$TMP/run/trials.jsonl" "$TMP/elsewhere/"
for f in experience.jsonl exploration.jsonl training_report.json; do
  [ -f "$TMP/run/$f" ] && cp "$TMP/run/$f" "$TMP/elsewhere/"
done
expect_bad_input "run.json: missing; give --stable-threshold" \
  summarize "$TMP/elsewhere/trials.jsonl" --out "$TMP/elsewhere/summary.json"
for args in "$TMP/run/trials.jsonl --out $TMP/a.json" \
            "$TMP/elsewhere/trials.jsonl --stable-threshold $threshold --out $TMP/b.json"; do
  # shellcheck disable=SC2086  # the paths hold no blanks (mktemp)
  "$GRASP" summarize $args 2>/dev/null || fail "grasp summarize $args failed"
done
# Without run.json the run's facts (objects, config) are absent, and without the stage logs the
# accounting; every other block is the same.
python3 - "$TMP/a.json" "$TMP/b.json" <<'PY' && echo "ok   summarize: run.json's threshold is the flag's" ||
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert b["config"] == {"absent": "no run.json (version 2) beside the trials"}, b["config"]
for facts in ("config", "objects_source", "stand_ins", "accounting"):
    a.pop(facts, None), b.pop(facts, None)
sys.exit(0 if a == b else 1)
PY
  fail "the summaries with run.json and with --stable-threshold $threshold differ beyond the run's facts"
# A replayed branch that differs by one byte fails every command that replays (issue 26): in a
# copy of the run, the first trial's line (in trials.jsonl and in its log, so that a resume keeps
# it) gets one digit of its "with" branch's final estimate changed. `grasp replay` of that trial
# and the snapshot stage of `grasp reproduce --snapshots 1` must both fail, naming the trial.
cp -r "$TMP/run" "$TMP/edited"
first=$(python3 - "$TMP/edited" <<'PY'
import json, sys
run = sys.argv[1]
first = min(json.loads(line)["key"] for line in open(run + "/trials.jsonl"))
for name in ("trials.jsonl", "trials.log.jsonl"):
    lines = open(f"{run}/{name}").read().splitlines()
    for n, text in enumerate(lines):
        if json.loads(text)["key"] != first:
            continue
        at = text.index('"final_p":', text.index('"with":{'))  # the with branch's estimate
        end = at + len('"final_p":')
        while end < len(text) and (text[end].isdigit() or text[end] in ".eE-"):
            end += 1
        digit = end - 1  # the number's last digit, one byte
        lines[n] = text[:digit] + str((int(text[digit]) + 1) % 10) + text[digit + 1:]
    open(f"{run}/{name}", "w").write("\n".join(lines) + "\n")
print(first)
PY
)
"$GRASP" replay --out "$TMP/edited" --key "$first" >"$TMP/edited.out" 2>"$TMP/edited.err"
status=$?
if (( status != 0 )) && grep -q "$first.*differs" "$TMP/edited.err"; then
  echo "ok   grasp replay of a line changed by one byte fails (status $status): $(tail -n 1 "$TMP/edited.err")"
else
  fail "grasp replay of $first changed by one byte: status $status, want a failure naming it:"
  cat "$TMP/edited.err"
fi
"$GRASP" reproduce --config "$TMP/small.yaml" --jobs 2 --progress none --snapshots 1 \
  --out "$TMP/edited" >"$TMP/edited.out" 2>"$TMP/edited.err"
status=$?
if (( status != 0 )) && grep -q "$first" "$TMP/edited.err" && [ ! -s "$TMP/edited.out" ]; then
  echo "ok   the snapshot stage fails on the changed line (status $status): $(grep "$first" "$TMP/edited.err" | tail -n 1)"
else
  fail "grasp reproduce --snapshots 1 on $first changed by one byte: status $status, want a failure naming it:"
  cat "$TMP/edited.err"
fi

sed -i 's/samples: 20/samples: 21/' "$TMP/small.yaml"
expect_bad_input "run.json: the run's config hash" replay --out "$TMP/run" --key "$key"

finish "replay checks"
