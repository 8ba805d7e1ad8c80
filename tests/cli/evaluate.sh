#!/usr/bin/env bash
# `grasp evaluate --out DIR` (issue 5): prints the held-out classifier report of a train folder
# (DIR/training_report.json): overall and per prototype (n, accuracy, ROC AUC, Brier, ECE), then
# the reliability table. Bad input (a missing folder or report, malformed JSON, a broken field)
# gives one "grasp: error:" line and exit status 2.
#
# The fixture is the held-out split of four grasps, p = 0.1, 0.4, 0.35, 0.8 for labels
# unstable, unstable, stable, stable, with 2 reliability bins (the figures of
# tests/grasp/stats/classification_metrics_test.cc): overall accuracy 0.75, AUC 0.75,
# Brier 0.158125, ECE 0.0875; prototype 2 holds (0.1, 0.8), prototype 10 holds (0.4, 0.35).
#
# Usage: bash tests/cli/evaluate.sh path/to/grasp   (ctest does this)
set -u

GRASP=${1:?usage: evaluate.sh path/to/grasp}
TMP=$(mktemp -d "${TMPDIR:-/tmp}/grasp_evaluate.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
FAILURES=0
fail() { echo "FAIL $CASE: $*"; FAILURES=$((FAILURES + 1)); }
begin() { CASE=$1; FAILURES_BEFORE=$FAILURES; }
passed() { if (( FAILURES == FAILURES_BEFORE )); then echo "ok   $CASE"; fi; }

run() {
  "$GRASP" evaluate "$@" >"$TMP/out" 2>"$TMP/err"
  STATUS=$?
  OUT=$(cat "$TMP/out")
  ERR=$(cat "$TMP/err")
}

# expect_line TEXT: stdout has a line that, with runs of spaces squeezed, equals TEXT.
expect_line() {
  tr -s ' ' <"$TMP/out" | grep -qxF -- "$1" || fail "no line '$1' in:"$'\n'"$OUT"
}

expect_one_error() {
  local needle=$1
  (( STATUS == 2 )) || fail "exit status $STATUS, want 2"
  local lines
  lines=$(grep -c . <<<"$ERR")
  (( lines == 1 )) || fail "$lines stderr lines, want 1: $ERR"
  [[ $ERR == "grasp: error: "* ]] || fail "stderr is not 'grasp: error: ...': $ERR"
  [[ $ERR == *"$needle"* ]] || fail "error line does not name '$needle': $ERR"
  [[ -z $OUT ]] || fail "stdout not empty: $OUT"
  passed
}

bin() {  # bin LOWER UPPER COUNT MEAN_P OBSERVED
  printf '{"lower": %s, "upper": %s, "count": %s, "mean_predicted": %s, "observed_rate": %s}' "$@"
}

mkdir -p "$TMP/run"
cat >"$TMP/run/training_report.json" <<JSON
{
  "held_out_objects": ["031_spoon", "proc_box_0004"],
  "train_samples": 78,
  "test_samples": 4,
  "classifier": {"num_examples": 4, "num_stable": 2, "accuracy": 0.75, "roc_auc": 0.75,
                 "brier_score": 0.158125, "log_loss": 0.6, "expected_calibration_error": 0.0875,
                 "reliability": [$(bin 0.0 0.5 3 0.2833333333333333 0.3333333333333333),
                                 $(bin 0.5 1.0 1 0.8 1.0)]},
  "per_prototype": {
    "10": {"num_examples": 2, "num_stable": 1, "accuracy": 0.5, "roc_auc": 0.0,
           "brier_score": 0.29125, "log_loss": 0.9, "expected_calibration_error": 0.125,
           "reliability": [$(bin 0.0 0.5 2 0.375 0.5), $(bin 0.5 1.0 0 0.0 0.0)]},
    "2": {"num_examples": 2, "num_stable": 1, "accuracy": 1.0, "roc_auc": 1.0,
          "brier_score": 0.025, "log_loss": 0.2, "expected_calibration_error": 0.15,
          "reliability": [$(bin 0.0 0.5 1 0.1 0.0), $(bin 0.5 1.0 1 0.8 1.0)]}
  },
  "predictor": {}
}
JSON

begin report
run --out "$TMP/run"
(( STATUS == 0 )) || fail "exit status $STATUS: $ERR"
expect_line "trained on 78 samples; tested on 4 samples of the held-out objects: 031_spoon, proc_box_0004"
expect_line " n stable accuracy ROC AUC Brier ECE"
expect_line "overall 4 2 0.7500 0.7500 0.1581 0.0875"
expect_line "prototype 2 2 1 1.0000 1.0000 0.0250 0.1500"
expect_line "prototype 10 2 1 0.5000 0.0000 0.2913 0.1250"
expect_line "reliability, overall: n = 4 (2 stable)"
expect_line " [0.00, 0.50) 3 0.283 0.333"
expect_line " [0.50, 1.00] 1 0.800 1.000"
# Prototypes in numeric order (2 before 10), and no per-prototype tables unless asked for.
[[ $(grep -n '^prototype' "$TMP/out" | head -n 1) == *"prototype 2 "* ]] || fail "prototype 2 is not first"
grep -q 'reliability, prototype' "$TMP/out" && fail "per-prototype tables printed without the flag"
passed

begin per_prototype_tables
run --out "$TMP/run" --per-prototype-tables
(( STATUS == 0 )) || fail "exit status $STATUS: $ERR"
expect_line "reliability, prototype 10: n = 2 (1 stable)"
expect_line " [0.00, 0.50) 2 0.375 0.500"
passed

begin missing_folder
run --out "$TMP/no_such_run"
expect_one_error "no_such_run: no such output folder"

begin missing_report
mkdir -p "$TMP/empty_run"
run --out "$TMP/empty_run"
expect_one_error "training_report.json: missing"

begin malformed_json
mkdir -p "$TMP/bad_json"
head -c 200 "$TMP/run/training_report.json" >"$TMP/bad_json/training_report.json"
run --out "$TMP/bad_json"
expect_one_error "training_report.json: not valid JSON"

begin broken_field
mkdir -p "$TMP/bad_field"
sed 's/"brier_score": 0.158125/"brier_score": "low"/' "$TMP/run/training_report.json" \
  >"$TMP/bad_field/training_report.json"
run --out "$TMP/bad_field"
expect_one_error "classifier: field 'brier_score'"

if (( FAILURES > 0 )); then
  echo "$FAILURES check(s) failed"
  exit 1
fi
echo "all evaluate checks passed"
