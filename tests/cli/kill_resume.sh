#!/usr/bin/env bash
# Crash safety of the real pipeline (issue 10): `grasp reproduce` killed with SIGKILL at a random
# moment, once in the exploration stage and once in the paired test trials, then resumed, must
# end with the same results as an uninterrupted run (the shared small run, tests/cli/
# train_small_run.sh): the canonical stage files and the dictionary byte for byte equal, and no
# finished trial logged twice. Then a stage log edited by hand must be refused as bad input
# (status 2, the file named).
#
# 1. A run from scratch of the small config (tests/cli/small_reproduce.yaml), killed after 1..4
#    exploration lines and resumed to the end of its exploration and prototype stages (`grasp
#    learn-prototypes`): exploration.jsonl and prototypes.json must be the small run's. The
#    later stages see the exploration only through these two files, so they are not rerun here.
# 2. A copy of the small run without its test trials, resumed on one shard of the test trials
#    (`--shard 1/6`: 7 of the 42 test objects), killed after 1..(shard size - 1) trial lines and
#    resumed: trials.jsonl must be the small run's lines of that shard (the copy of the small run
#    resumed on the same shard, which runs nothing), and the trained stages must not have run
#    again (their logs unchanged).
# The kill points are drawn at random, so repeated runs cover different moments.
#
# Usage: bash tests/cli/kill_resume.sh path/to/grasp path/to/small_run   (from the source tree;
# ctest does this, after its fixture small_run). Skipped (exit 77) without GRASP_YCB_DIR: the
# stand-ins would do, but this is about the pipeline the reproduction runs.
set -u
# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"
skip_without_ycb
make_tmp kill_resume

ARGS=(reproduce --config "$SMALL_CONFIG" --shard 1/6 --jobs 2 --progress none)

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

# expect_same FILE DIR REFERENCE_DIR WHAT: FILE is byte for byte the same in both folders.
expect_same() {
  cmp -s "$3/$1" "$2/$1" && echo "ok   $1 identical" || fail "$1 differs from $4"
}

# No finished trial repeated: every key appears once in the stage log LOG.
expect_no_repeats() {
  local dups
  dups=$(python3 -c 'import json,sys,collections; c=collections.Counter(json.loads(l)["key"] for l in open(sys.argv[1])); print(sum(v-1 for v in c.values()))' "$1")
  (( dups == 0 )) && echo "ok   $(basename "$1"): no trial logged twice" ||
    fail "$(basename "$1"): $dups trials logged twice"
}

# 1. Killed in exploration.
run_until_killed "$TMP/explore" exploration.log.jsonl $((1 + RANDOM % 4))
[ -f "$TMP/explore/prototypes.json" ] && fail "prototypes.json exists after a kill in exploration"
"$GRASP" learn-prototypes --config "$SMALL_CONFIG" --jobs 2 --progress none --out "$TMP/explore" \
  >"$TMP/explore.out" 2>"$TMP/explore.err" ||
  { fail "resumed exploration failed:"; cat "$TMP/explore.err"; exit 1; }
for f in exploration.jsonl prototypes.json; do
  expect_same "$f" "$TMP/explore" "$SMALL_RUN" "the uninterrupted small run's"
done
expect_no_repeats "$TMP/explore/exploration.log.jsonl"

# 2. Killed in the paired test trials.
copy_small_run "$TMP/ref"
"$GRASP" "${ARGS[@]}" --out "$TMP/ref" >"$TMP/ref.out" 2>"$TMP/ref.err" ||
  { fail "the small run's shard 1/6:"; cat "$TMP/ref.err"; exit 1; }
num_trials=$(lines "$TMP/ref/trials.jsonl")
(( num_trials >= 2 )) || { fail "the shard has $num_trials test trials, want >= 2"; exit 1; }
copy_small_run "$TMP/run"
rm -rf "$TMP/run"/{trials.jsonl,trials.log.jsonl,summary.json,report}
run_until_killed "$TMP/run" trials.log.jsonl $((1 + RANDOM % (num_trials - 1)))
"$GRASP" "${ARGS[@]}" --out "$TMP/run" >"$TMP/run.out" 2>"$TMP/run.err" ||
  { fail "resumed run failed:"; cat "$TMP/run.err"; exit 1; }
expect_same trials.jsonl "$TMP/run" "$TMP/ref" "the uninterrupted small run's lines of its shard"
expect_no_repeats "$TMP/run/trials.log.jsonl"
for log in exploration experience; do
  cmp -s "$SMALL_RUN/$log.log.jsonl" "$TMP/run/$log.log.jsonl" &&
    echo "ok   $log.log.jsonl unchanged: the killed and resumed run did not run that stage again" ||
    fail "$log.log.jsonl changed: the resumed run ran the $log stage again"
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

finish "kill and resume checks"
