#!/usr/bin/env bash
# Crash safety of the real pipeline (issue 10): `grasp reproduce` killed with SIGKILL at a random
# moment, twice (once in the exploration stage, once in the paired test trials), then resumed,
# must end with the same results as an uninterrupted run: every canonical stage file, the learned
# models and the training report byte for byte equal, and no finished trial logged twice. Then a
# stage log edited by hand must be refused as bad input (status 2, the file named).
#
# To stay small (about a minute per run on 2 cores) it uses a reduced config
# (tests/cli/small_reproduce.yaml) and one shard of the test trials (`--shard 1/6`: 7 of the 42
# test objects). The kill points are drawn at random: after 1..4 exploration lines and after
# 1..(shard size - 1) test trial lines, so repeated runs cover different moments.
#
# Usage: bash tests/cli/kill_resume.sh path/to/grasp   (from the source tree; ctest does this)
# Skipped (exit 77) without GRASP_YCB_DIR: the stand-ins would do, but this is about the pipeline
# the reproduction runs.
set -u

GRASP=${1:?usage: kill_resume.sh path/to/grasp}
if [ -z "${GRASP_YCB_DIR:-}" ]; then
  echo "GRASP_YCB_DIR is not set: skipping"
  exit 77
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/grasp_kill_resume.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
FAILURES=0
fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }

cp tests/cli/small_reproduce.yaml "$TMP/small.yaml"
ARGS=(reproduce --config "$TMP/small.yaml" --shard 1/6 --jobs 2 --progress none)

lines() { if [ -f "$1" ]; then wc -l <"$1"; else echo 0; fi; }

# run_until_killed OUT LOG N: starts the run into OUT and kills it (SIGKILL) as soon as LOG holds
# at least N complete lines. Fails if the run finishes first.
run_until_killed() {
  local out=$1 log=$2 n=$3
  "$GRASP" "${ARGS[@]}" --out "$out" >"$TMP/killed.out" 2>"$TMP/killed.err" &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null && (( $(lines "$out/$log") < n )); do sleep 0.05; done
  if kill -9 "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null
    echo "killed after $(lines "$out/$log") lines of $log (wanted >= $n)"
  else
    wait "$pid"
    fail "the run ended (status $?) before $log had $n lines; see:"; cat "$TMP/killed.err"
  fi
}

"$GRASP" "${ARGS[@]}" --out "$TMP/ref" >"$TMP/ref.out" 2>"$TMP/ref.err" ||
  { fail "uninterrupted run failed:"; cat "$TMP/ref.err"; exit 1; }
num_trials=$(lines "$TMP/ref/trials.jsonl")
(( num_trials >= 2 )) || { fail "the shard has $num_trials test trials, want >= 2"; exit 1; }

run_until_killed "$TMP/run" exploration.log.jsonl $((1 + RANDOM % 4))
[ -f "$TMP/run/prototypes.json" ] && fail "prototypes.json exists after a kill in exploration"
run_until_killed "$TMP/run" trials.log.jsonl $((1 + RANDOM % (num_trials - 1)))
"$GRASP" "${ARGS[@]}" --out "$TMP/run" >"$TMP/run.out" 2>"$TMP/run.err" ||
  { fail "resumed run failed:"; cat "$TMP/run.err"; exit 1; }

for f in exploration.jsonl experience.jsonl trials.jsonl prototypes.json stability_model.json \
         predictor.json residual_predictor.json naive_predictor.json training_report.json; do
  cmp -s "$TMP/ref/$f" "$TMP/run/$f" && echo "ok   $f identical" ||
    fail "$f differs from the uninterrupted run's"
done
# No finished trial repeated: every key appears once in each stage log of the killed run.
for log in exploration experience trials; do
  dups=$(python3 -c 'import json,sys,collections; c=collections.Counter(json.loads(l)["key"] for l in open(sys.argv[1])); print(sum(v-1 for v in c.values()))' "$TMP/run/$log.log.jsonl")
  (( dups == 0 )) && echo "ok   $log.log.jsonl: no trial logged twice" ||
    fail "$log.log.jsonl: $dups trials logged twice"
done

# A stage log edited by hand is bad input, not an internal error: a resumed run that must retrain
# from an experience line whose prototype is text stops with status 2, naming the file.
cp -r "$TMP/run" "$TMP/edited"
rm "$TMP/edited"/{stability_model,predictor,residual_predictor,naive_predictor}.json "$TMP/edited/training_report.json"
python3 - "$TMP/edited/experience.log.jsonl" <<'EOF'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
next(l for l in lines if l.get("status") == "ok")["prototype"] = "one"
open(sys.argv[1], "w").write("".join(json.dumps(l) + "\n" for l in lines))
EOF
"$GRASP" "${ARGS[@]}" --out "$TMP/edited" >"$TMP/edited.out" 2>"$TMP/edited.err"
status=$?
last=$(tail -n 1 "$TMP/edited.err")
if (( status == 2 )) && [[ $last == "grasp: error: $TMP/edited/experience.jsonl: "* ]]; then
  echo "ok   an edited experience log: $last"
else
  fail "an edited experience log gave status $status and: $last"
fi

if (( FAILURES > 0 )); then echo "$FAILURES failure(s)"; exit 1; fi
echo "all ok"
