#!/usr/bin/env bash
# The shared small run (ctest small_run_train, the fixture small_run): one `grasp reproduce` of
# tests/cli/small_reproduce.yaml, every stage (exploration, prototypes, experience, training, the
# 42 paired test trials, summary and report), into OUT. The tests that need a trained run
# (cli_kill_resume, cli_replay, ReportBrowser, cluster_reproduce_array: FIXTURES_REQUIRED
# small_run) copy OUT into their own temporary folder and resume the copy with the same config
# content, so that no stage whose result is there runs again (experiments/src/pipeline.h); the
# small config is trained once per ctest run instead of once per test. About 90 s on the shared
# 2-core machine (docs/performance.md).
#
# Usage: bash tests/cli/train_small_run.sh path/to/grasp OUT   (ctest passes
# <build>/test-fixtures/small_run). OUT is deleted first: the run is always made by this build.
# Uses GRASP_YCB_DIR when set, else the built-in stand-ins, like the tests that copy it (those
# that need the mirror skip without it).
set -u

GRASP=${1:?usage: train_small_run.sh path/to/grasp OUT}
OUT=${2:?usage: train_small_run.sh path/to/grasp OUT}
SOURCE_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

rm -rf "$OUT"
mkdir -p "$OUT"
started=$SECONDS
"$GRASP" reproduce --config "$SOURCE_DIR/tests/cli/small_reproduce.yaml" --jobs "$(nproc)" \
  --progress none --out "$OUT" || { echo "FAIL: grasp reproduce of the small config failed"; exit 1; }
echo "ok   the small run in $OUT: $(wc -l <"$OUT/trials.jsonl") test trials in $((SECONDS - started)) s"
