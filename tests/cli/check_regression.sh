#!/usr/bin/env bash
# `grasp check-regression` on hand-made summaries (docs/regression.md): a rate at or above the
# lower end of the baseline's 95% Wilson interval passes, one below it fails with exit status 1
# and a REGRESSION row, and a metric the baseline does not have yet is shown, not checked. A
# truncated or ill-typed summary or baseline is bad input: status 2, the file and field named.
# Every method row the baseline has (its "methods" block) is guarded too.
#
# Usage: bash tests/cli/check_regression.sh path/to/grasp   (ctest does this)
set -u

GRASP=${1:?usage: check_regression.sh path/to/grasp}
TMP=$(mktemp -d "${TMPDIR:-/tmp}/grasp_check_regression.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
FAILURES=0
fail() { echo "FAIL $CASE: $*"; FAILURES=$((FAILURES + 1)); }

# summary RAISED: a summary with fixed Table 1 and classifier counts and RAISED of 15 executed
# actions with b2 > a.
summary() {
  cat <<EOF
{"table1": {"with": {"total": {"stable": 6, "n": 41}, "predicted_unstable": {"stable": 2, "n": 33}},
            "without": {"total": {"stable": 6, "n": 41}}},
 "training": {"classifier": {"num_examples": 21, "num_correct": 18, "accuracy": 0.857142857}},
 "adaption": {"steps": {"n": 15, "raised": $1}}}
EOF
}
summary 8 >"$TMP/base_summary.json"
"$GRASP" check-regression --summary "$TMP/base_summary.json" --baseline "$TMP/baseline.json" \
  --update >/dev/null || { echo "FAIL: --update failed"; exit 1; }

# check CASE RAISED WANT_STATUS ROW_PATTERN
check() {
  CASE=$1
  summary "$2" >"$TMP/now.json"
  "$GRASP" check-regression --summary "$TMP/now.json" --baseline "$TMP/baseline.json" >"$TMP/out" 2>&1
  local status=$?
  (( status == $3 )) || fail "exit status $status, want $3"
  grep -q -- "$4" "$TMP/out" || fail "no row matching '$4'"
  if (( FAILURES == 0 )); then echo "ok   $CASE"; else cat "$TMP/out"; fi
}
# Baseline 8/15 raised: the Wilson interval's lower end is 30.1%, so 5/15 (33.3%) is within the
# noise and 4/15 (26.7%) is a regression.
check unchanged 8 0 'raised p (b2 > a) .* 8/15 .* ok'
check within_interval 5 0 'raised p (b2 > a) .* 5/15 .* ok'
check below_interval 4 1 'raised p (b2 > a) .* 4/15 .*REGRESSION'

# A baseline written before the metric existed: the row is shown and not checked.
CASE=old_baseline
python3 -c 'import json,sys; b=json.load(open(sys.argv[1])); b.pop("adaption"); json.dump(b, open(sys.argv[1], "w"))' \
  "$TMP/baseline.json"
summary 0 >"$TMP/now.json"
"$GRASP" check-regression --summary "$TMP/now.json" --baseline "$TMP/baseline.json" >"$TMP/out" 2>&1 ||
  fail "exit status $?, want 0"
grep -q 'raised p (b2 > a) .*no baseline' "$TMP/out" || fail "no '(no baseline)' row"
if (( FAILURES == 0 )); then echo "ok   $CASE"; else cat "$TMP/out"; fi

# Method rows (issue 28): the success of every row of the baseline's methods block but "with"
# (guarded as table1.with) is checked like the other rates, and a run without a row the baseline
# has fails it (0 of 0).
# rows_summary STABLE: the base summary with the replan row at STABLE of 12.
rows_summary() {
  python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
s["methods"] = {"with": {"total": {"stable": 6, "n": 41}},
                "replan": {"total": {"stable": int(sys.argv[2]), "n": 12}}}
print(json.dumps(s))' "$TMP/base_summary.json" "$1"
}
rows_summary 10 >"$TMP/rows_now.json"
"$GRASP" check-regression --summary "$TMP/rows_now.json" --baseline "$TMP/rows_baseline.json" \
  --update >/dev/null || fail "--update with method rows failed"
CASE=rows_baseline
python3 -c 'import json, sys
b = json.load(open(sys.argv[1]))
assert b["methods"] == {"replan": {"total": {"stable": 10, "n": 12}}}, b.get("methods")' \
  "$TMP/rows_baseline.json" || fail "the baseline does not hold the replan row alone"
# rows_check CASE STABLE WANT_STATUS ROW_PATTERN: a run with the replan row at STABLE of 12 (or
# without it: STABLE "none").
rows_check() {
  CASE=$1
  local before=$FAILURES
  if [[ $2 == none ]]; then cp "$TMP/base_summary.json" "$TMP/now.json"; else rows_summary "$2" >"$TMP/now.json"; fi
  "$GRASP" check-regression --summary "$TMP/now.json" --baseline "$TMP/rows_baseline.json" >"$TMP/out" 2>&1
  local status=$?
  (( status == $3 )) || fail "exit status $status, want $3"
  grep -q -- "$4" "$TMP/out" || fail "no row matching '$4'"
  if (( FAILURES == before )); then echo "ok   $CASE"; else cat "$TMP/out"; fi
}
# Baseline 10/12: the Wilson interval's lower end is 55.2%, so 7/12 (58.3%) passes, 6/12 fails.
rows_check row_unchanged 10 0 'success of row replan .* 10/12 .* ok'
rows_check row_within_interval 7 0 'success of row replan .* 7/12 .* ok'
rows_check row_below_interval 6 1 'success of row replan .* 6/12 .*REGRESSION'
rows_check row_missing none 1 'success of row replan .* 0/0 .*REGRESSION'
grep -q 'success of row with' "$TMP/out" && fail "the paper's row is guarded twice"

# Bad input is status 2 (not 1, which means a regression), with one error line naming the file
# and the field, and no table.
# bad CASE FILE_ARG NEEDLE: FILE_ARG is "summary" or "baseline", the other file is a valid one.
bad() {
  CASE=$1
  local before=$FAILURES
  if [[ $2 == summary ]]; then
    "$GRASP" check-regression --summary "$TMP/bad.json" --baseline "$TMP/baseline.json" >"$TMP/out" 2>"$TMP/err"
  else
    "$GRASP" check-regression --summary "$TMP/base_summary.json" --baseline "$TMP/bad.json" >"$TMP/out" 2>"$TMP/err"
  fi
  local status=$?
  (( status == 2 )) || fail "exit status $status, want 2"
  [[ -s $TMP/out ]] && fail "printed a table: $(cat "$TMP/out")"
  grep -q -- "grasp: error: $TMP/bad.json: .*$3" "$TMP/err" || fail "stderr does not name the file and '$3': $(cat "$TMP/err")"
  if (( FAILURES == before )); then echo "ok   $CASE: $(cat "$TMP/err")"; fi
}
summary 8 | head -c 60 >"$TMP/bad.json"
bad truncated_summary summary 'not valid JSON'
summary 8 | sed 's/"raised": 8/"raised": "8"/' >"$TMP/bad.json"
bad count_is_text summary '/adaption/steps/raised: must be a count'
summary 8 | sed 's/"num_correct": 18/"num_correct": 22/' >"$TMP/bad.json"
bad more_correct_than_examples summary '/training/classifier/num_correct = 22 is more than /training/classifier/num_examples = 21'
python3 -c 'import json,sys; b=json.load(open(sys.argv[1])); b["table1"]["with"]["total"]["stable"]=42; print(json.dumps(b))' \
  "$TMP/baseline.json" >"$TMP/bad.json"
bad more_successes_than_trials baseline '/table1/with/total/stable = 42 is more than /table1/with/total/n = 41'
: >"$TMP/bad.json"
bad empty_baseline baseline 'not valid JSON'

if (( FAILURES > 0 )); then echo "$FAILURES failure(s)"; exit 1; fi
echo "all ok"
