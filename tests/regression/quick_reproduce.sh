#!/usr/bin/env bash
# Regression guard (ctest label `regression`): the quick reproduction from its fixed seeds, its
# rates compared with tests/regression/baseline_quick.json by `grasp check-regression`.
# Refresh the baseline (and commit the diff) with:
#   build/bin/grasp reproduce --quick --out /tmp/q && \
#   build/bin/grasp check-regression --summary /tmp/q/summary.json \
#       --baseline tests/regression/baseline_quick.json --update
set -euo pipefail
grasp=$1
if [ -z "${GRASP_YCB_DIR:-}" ]; then
  echo "GRASP_YCB_DIR is not set: the baseline is for the YCB objects; skipping"
  exit 77
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$grasp" reproduce --quick --out "$out" --progress none
"$grasp" check-regression --summary "$out/summary.json" \
  --baseline "$(dirname "$0")/baseline_quick.json"
